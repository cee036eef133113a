// Pass 5: a rate for every block: declared, or inherited from its drivers.

#include <cmath>
#include <deque>
#include <numeric>

#include "passes.hpp"
#include "tandem/embed/compiler.hpp"

namespace tandem::passes {
namespace {

/// `period` in base steps; it must be a whole number of them.
std::int64_t ticks_of(const CompiledBlock& block, double period, double step) {
  if (period == 0.0) return 1;
  const double ratio = period / step;
  const double rounded = std::round(ratio);
  if (!(rounded <= static_cast<double>(kMaxTicks))) {
    const SourceLocation given = block.period_location();
    const SourceLocation where = given.line > 0 ? given : block.location();
    throw DiagramError(where, "block '" + block.name + "': period " + format_number(period) +
                                  " s is more than the " + std::to_string(kMaxTicks) +
                                  " ticks a run may have");
  }
  if (rounded < 1 || std::abs(ratio - rounded) > 1e-9 * std::max(1.0, ratio)) {
    const SourceLocation given = block.period_location();
    const SourceLocation where = given.line > 0 ? given : block.location();
    throw DiagramError(where, "block '" + block.name + "': period " + std::to_string(period) +
                                  " s is not a multiple of the base step " + std::to_string(step) +
                                  " s");
  }
  return static_cast<std::int64_t>(rounded);
}

}  // namespace

void resolve_sample_times(const Connections& connections, CompiledDiagram& diagram) {
  auto& blocks = diagram.blocks;
  const std::size_t n = blocks.size();
  std::vector<bool> known(n, false);
  for (std::size_t b = 0; b < n; ++b) {
    CompiledBlock& block = blocks[b];
    const SampleTime st = block.block->sample_time();
    switch (st.kind) {
      case SampleTime::Kind::kContinuous:
        block.rate = Rate::kContinuous;
        known[b] = true;
        break;
      case SampleTime::Kind::kDiscrete:
        block.rate = Rate::kDiscrete;
        block.period_ticks = ticks_of(block, st.period, diagram.step);
        known[b] = true;
        break;
      case SampleTime::Kind::kConstant:
        block.rate = Rate::kConstant;
        known[b] = true;
        break;
      case SampleTime::Kind::kInherited:
        break;
    }
    if (block.block->continuous_state_size() > 0 && block.rate != Rate::kContinuous)
      throw DiagramError(block.location(),
                         "block '" + block.name + "' has continuous states but is not continuous");
  }
  // Inherited blocks take the combined rate of their drivers: continuous if any driver is,
  // else the gcd of the discrete periods, else constant. A worklist: a block is looked at
  // again only when a driver's rate changed, so that the pass is linear in the wires.
  std::vector<std::vector<int>> readers(n);
  for (std::size_t b = 0; b < n; ++b)
    for (const PortRef& d : connections.driver[b]) readers[d.block].push_back(static_cast<int>(b));
  std::deque<int> work;
  std::vector<bool> queued(n, false);
  for (std::size_t b = 0; b < n; ++b)
    if (known[b])
      for (int reader : readers[b])
        if (!queued[reader]) {
          queued[reader] = true;
          work.push_back(reader);
        }
  while (!work.empty()) {
    const int b = work.front();
    work.pop_front();
    queued[b] = false;
    if (blocks[b].block->sample_time().kind != SampleTime::Kind::kInherited) continue;
    bool any = false, continuous = false;
    std::int64_t ticks = 0;
    for (const PortRef& d : connections.driver[b]) {
      if (!known[d.block]) continue;
      any = true;
      const CompiledBlock& driver = blocks[d.block];
      if (driver.rate == Rate::kContinuous) continuous = true;
      if (driver.rate == Rate::kDiscrete) ticks = std::gcd(ticks, driver.period_ticks);
    }
    if (!any) continue;
    const Rate rate = continuous  ? Rate::kContinuous
                      : ticks > 0 ? Rate::kDiscrete
                                  : Rate::kConstant;
    const std::int64_t period = rate == Rate::kDiscrete ? ticks : 1;
    CompiledBlock& block = blocks[b];
    if (!known[b] || block.rate != rate || block.period_ticks != period) {
      block.rate = rate;
      block.period_ticks = period;
      known[b] = true;
      for (int reader : readers[b])
        if (!queued[reader]) {
          queued[reader] = true;
          work.push_back(reader);
        }
    }
  }
  for (std::size_t b = 0; b < n; ++b)
    if (!known[b]) {
      blocks[b].rate = Rate::kDiscrete;  // nothing drives it: run at the base rate
      blocks[b].period_ticks = 1;
    }
}

}  // namespace tandem::passes
