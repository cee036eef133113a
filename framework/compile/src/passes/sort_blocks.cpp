// Pass 6: the execution order, each block after those whose outputs it reads directly.

#include <algorithm>
#include <set>

#include "passes.hpp"

namespace tandem::passes {
namespace {

[[noreturn]] void report_loop(const Connections& connections, const CompiledDiagram& diagram,
                              const std::vector<int>& pending) {
  // Walk backwards along unsatisfied feed-through inputs until a block repeats.
  int b = 0;
  while (pending[b] == 0) ++b;
  std::vector<int> path;
  std::vector<int> seen(pending.size(), -1);
  while (seen[b] < 0) {
    seen[b] = static_cast<int>(path.size());
    path.push_back(b);
    const auto& inputs = diagram.blocks[b].block->inputs();
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const int d = connections.driver[b][i].block;
      if (inputs[i].direct_feedthrough && pending[d] > 0) {
        b = d;
        break;
      }
    }
  }
  std::vector<int> cycle(path.begin() + seen[b], path.end());
  std::reverse(cycle.begin(), cycle.end());
  // Start at the block declared first, so the message reads in file order.
  std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end()), cycle.end());
  std::string chain;
  for (int c : cycle) chain += diagram.blocks[c].name + " -> ";
  chain += diagram.blocks[cycle.front()].name;
  throw DiagramError(diagram.blocks[cycle.front()].location(),
                     "algebraic loop: " + chain +
                         " (each feeds its input straight through to its output; break the "
                         "loop with a block that has state, such as unit_delay or integrator)");
}

}  // namespace

std::vector<int> sort_blocks(const Connections& connections, const CompiledDiagram& diagram) {
  const std::size_t n = diagram.blocks.size();
  std::vector<std::vector<int>> readers(n);
  std::vector<int> pending(n, 0);
  for (std::size_t b = 0; b < n; ++b) {
    const auto& inputs = diagram.blocks[b].block->inputs();
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      if (!inputs[i].direct_feedthrough) continue;
      readers[connections.driver[b][i].block].push_back(static_cast<int>(b));
      ++pending[b];
    }
  }
  // Among the blocks that are ready, the one declared first runs first: a stable order.
  std::set<int> ready;
  for (std::size_t b = 0; b < n; ++b)
    if (pending[b] == 0) ready.insert(static_cast<int>(b));
  std::vector<int> order;
  while (!ready.empty()) {
    const int b = *ready.begin();
    ready.erase(ready.begin());
    order.push_back(b);
    for (int reader : readers[b])
      if (--pending[reader] == 0) ready.insert(reader);
  }
  if (order.size() != n) report_loop(connections, diagram, pending);
  return order;
}

}  // namespace tandem::passes
