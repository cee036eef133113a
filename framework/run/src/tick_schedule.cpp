#include "tick_schedule.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include "scalar_kernel.hpp"

namespace tandem {

namespace {
/// At most this many calls in all the per-tick lists together; beyond, periods are tested.
constexpr std::int64_t kMaxScheduledCalls = std::int64_t{1} << 18;  // 6 MiB of calls
}  // namespace

TickSchedule::TickSchedule(const CompiledDiagram& diagram, const std::vector<const Block*>& blocks,
                           const std::vector<Context>& contexts, bool prune_minor_steps)
    : prune_minor_steps_(prune_minor_steps) {
  std::int64_t lcm = 1;
  for (int b : diagram.order) {
    const auto& block = diagram.blocks[static_cast<std::size_t>(b)];
    if (block.rate != Rate::kDiscrete) continue;
    if (lcm <= kMaxScheduledCalls) lcm = std::lcm(lcm, block.period_ticks);
  }
  const auto count = static_cast<std::int64_t>(diagram.order.size());
  phases_ = (lcm <= kMaxScheduledCalls && lcm * count <= kMaxScheduledCalls) ? lcm : 1;
  const bool test_periods = phases_ == 1 && lcm > 1;

  outputs_.resize(static_cast<std::size_t>(phases_));
  updates_.resize(static_cast<std::size_t>(phases_));
  for (int b : diagram.order) {
    const auto& block = diagram.blocks[static_cast<std::size_t>(b)];
    const Block* run_block = blocks[static_cast<std::size_t>(b)];
    const ScheduledCall call{run_block, &contexts[static_cast<std::size_t>(b)], b, 1};
    initial_outputs_.push_back(call);
    if (block.rate == Rate::kContinuous) {
      continuous_outputs_.push_back(call);
      for (auto& list : outputs_) list.push_back(call);
      // A continuous block's update() (a mode it keeps between its events) runs every tick.
      if (run_block->has_update())
        for (auto& list : updates_) list.push_back(call);
    }
    if (run_block->continuous_state_size() > 0) derivatives_.push_back(call);
    if (block.rate != Rate::kDiscrete) continue;
    const bool updates = run_block->has_update();
    if (test_periods) {
      ScheduledCall tested = call;
      tested.period = block.period_ticks;
      outputs_[0].push_back(tested);
      if (updates) updates_[0].push_back(tested);
      continue;
    }
    for (std::int64_t phase = 0; phase < phases_; phase += block.period_ticks) {
      outputs_[static_cast<std::size_t>(phase)].push_back(call);
      if (updates) updates_[static_cast<std::size_t>(phase)].push_back(call);
    }
  }
  if (prune_minor_steps_)
    find_minor_outputs(diagram, blocks);
  else
    minor_outputs_ = continuous_outputs_;
  derivatives_after_minor_outputs_ = derivatives_;
}

TickSchedule::~TickSchedule() = default;

void TickSchedule::fuse_scalar_blocks() {
  const std::vector<int> written =
      tandem::fuse_scalar_blocks(minor_outputs_, kernels_, &derivatives_);
  derivatives_after_minor_outputs_.clear();
  for (const ScheduledCall& call : derivatives_)
    if (std::find(written.begin(), written.end(), call.index) == written.end())
      derivatives_after_minor_outputs_.push_back(call);
  tandem::fuse_scalar_blocks(continuous_outputs_, kernels_);
  for (auto& list : outputs_) tandem::fuse_scalar_blocks(list, kernels_);
}

void TickSchedule::find_minor_outputs(const CompiledDiagram& diagram,
                                      const std::vector<const Block*>& blocks) {
  const std::size_t count = diagram.blocks.size();
  // The drivers of each block's inputs, from the flattened wires.
  std::vector<std::vector<CompiledWire>> drivers(count);
  for (const CompiledWire& wire : diagram.wires)
    if (wire.to_block >= 0 && wire.from_block >= 0)
      drivers[static_cast<std::size_t>(wire.to_block)].push_back(wire);
  // Backwards from what a minor step must produce: the derivatives of the blocks with
  // continuous states and the zero-crossing functions read any of their inputs (and the
  // blocks compute their own outputs, which their hooks may read). A continuous block whose
  // output is needed needs the inputs its output reads (direct feedthrough); a discrete or
  // constant block's output is held through the step and is not computed again.
  std::vector<char> needed(count, 0);
  std::vector<char> all_inputs(count, 0);
  std::vector<int> pending;
  for (std::size_t b = 0; b < count; ++b) {
    const Block* block = blocks[b];
    if (block->continuous_state_size() > 0 || block->zero_crossing_count() > 0) {
      needed[b] = 1;
      all_inputs[b] = 1;
      pending.push_back(static_cast<int>(b));
    }
  }
  while (!pending.empty()) {
    const auto b = static_cast<std::size_t>(pending.back());
    pending.pop_back();
    const auto& inputs = blocks[b]->inputs();
    for (const CompiledWire& wire : drivers[b]) {
      const auto port = static_cast<std::size_t>(wire.to_port);
      if (!all_inputs[b] && port < inputs.size() && !inputs[port].direct_feedthrough) continue;
      minor_reads_.emplace_back(wire.from_block, wire.from_port);
      const auto from = static_cast<std::size_t>(wire.from_block);
      if (needed[from] || diagram.blocks[from].rate != Rate::kContinuous) continue;
      needed[from] = 1;
      pending.push_back(wire.from_block);
    }
  }
  std::sort(minor_reads_.begin(), minor_reads_.end());
  minor_reads_.erase(std::unique(minor_reads_.begin(), minor_reads_.end()), minor_reads_.end());
  for (const ScheduledCall& call : continuous_outputs_)
    if (needed[static_cast<std::size_t>(call.index)]) minor_outputs_.push_back(call);
}

std::uint32_t TickSchedule::minor_reads_of(int b) const {
  if (!prune_minor_steps_) return ~std::uint32_t{0};
  std::uint32_t ports = 0;
  const auto first = std::lower_bound(minor_reads_.begin(), minor_reads_.end(),
                                      std::make_pair(b, std::numeric_limits<int>::min()));
  for (auto read = first; read != minor_reads_.end() && read->first == b; ++read)
    if (read->second < 32) ports |= std::uint32_t{1} << read->second;
  return ports;
}

bool TickSchedule::read_by_minor_steps(int b, int port) const {
  return std::binary_search(minor_reads_.begin(), minor_reads_.end(), std::make_pair(b, port));
}

}  // namespace tandem
