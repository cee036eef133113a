#pragma once
// The simulator's flat schedule: for each tick, the list of block hooks that run, worked out
// once at construction so that the step loop does no per-block rate tests.

#include <cstdint>
#include <memory>
#include <vector>

#include "tandem/context.hpp"
#include "tandem/embed/compiled_diagram.hpp"

namespace tandem {

class ScalarKernel;

/// One call of a block hook: the block, its context, its index in CompiledDiagram::blocks
/// (for messages) and the period in ticks at which it runs (1: every tick of its list).
struct ScheduledCall {
  const Block* block = nullptr;
  const Context* context = nullptr;
  int index = 0;
  std::int64_t period = 1;
  /// Set for a kernel of fused scalar blocks (scalar_kernel.hpp), which this call computes in
  /// place of `block`'s output (`block`: the kernel's last, which messages name).
  const ScalarKernel* kernel = nullptr;

  bool hits(std::int64_t tick) const { return period == 1 || tick % period == 0; }
};

/// The calls of a compiled diagram by tick. Discrete rates repeat with the least common
/// multiple L of their periods: the schedule keeps one list per tick modulo L, each holding
/// exactly the blocks that run then (period 1). When L lists would be too large, it keeps one
/// list whose discrete entries test their period.
class TickSchedule {
 public:
  /// `blocks[b]` is the run's block b and `contexts[b]` its context; they must outlive the
  /// schedule. `prune_minor_steps` false: minor_outputs() is every continuous block and every
  /// held output counts as read (SimulatorOptions::minor_steps_compute_all).
  TickSchedule(const CompiledDiagram& diagram, const std::vector<const Block*>& blocks,
               const std::vector<Context>& contexts, bool prune_minor_steps = true);
  ~TickSchedule();
  TickSchedule(const TickSchedule&) = delete;
  TickSchedule& operator=(const TickSchedule&) = delete;

  /// Replaces runs of scalar blocks by fused kernels (scalar_kernel.hpp) in the lists of
  /// outputs: the minor steps' (whose kernels also write integrators' derivatives), every
  /// tick's and the continuous blocks'. Called once the contexts' minor reads are set (they
  /// are per block).
  void fuse_scalar_blocks();

  /// What computes outputs at t = 0: every block, constants included, in execution order.
  const std::vector<ScheduledCall>& initial_outputs() const { return initial_outputs_; }
  /// Outputs at major step `tick` > 0: continuous blocks and the discrete ones that hit.
  const std::vector<ScheduledCall>& outputs(std::int64_t tick) const {
    return outputs_[static_cast<std::size_t>(tick % phases_)];
  }
  /// Updates at `tick`: the discrete blocks that hit and the continuous ones, each with an
  /// update() of its own.
  const std::vector<ScheduledCall>& updates(std::int64_t tick) const {
    return updates_[static_cast<std::size_t>(tick % phases_)];
  }
  /// Outputs of every continuous block, in execution order: what a major step (and an event)
  /// computes of the continuous part.
  const std::vector<ScheduledCall>& continuous_outputs() const { return continuous_outputs_; }
  /// Outputs of the continuous blocks that the derivatives and the zero-crossing functions
  /// depend on: what a solver's minor step (an RK stage, an implicit residual) computes. A
  /// continuous block whose outputs reach only discrete updates, logs, metrics and sinks is
  /// left to the major step, as Simulink's minor time steps do.
  const std::vector<ScheduledCall>& minor_outputs() const { return minor_outputs_; }
  /// Whether the minor steps read output `port` of block `b` (a held output of a discrete or
  /// constant block that changes must then restart a multistep solver).
  bool read_in_minor_steps(int b, int port) const {
    return !prune_minor_steps_ || read_by_minor_steps(b, port);
  }
  /// The outputs of block `b` that the minor steps read, bit p for port p (ports from 32 on
  /// are not represented: Context counts them as read); every bit when not pruning.
  std::uint32_t minor_reads_of(int b) const;
  /// Blocks with continuous states, whose derivatives() the solver needs.
  const std::vector<ScheduledCall>& derivatives() const { return derivatives_; }
  /// The derivatives() to call after the minor steps' outputs: those the kernels of
  /// minor_outputs() do not write themselves (all of derivatives() until fused).
  const std::vector<ScheduledCall>& derivatives_after_minor_outputs() const {
    return derivatives_after_minor_outputs_;
  }
  /// Number of per-tick lists (L, or 1 when the periods are tested per call).
  std::int64_t phases() const { return phases_; }

 private:
  void find_minor_outputs(const CompiledDiagram& diagram, const std::vector<const Block*>& blocks);

  bool prune_minor_steps_ = true;

  std::int64_t phases_ = 1;
  std::vector<ScheduledCall> initial_outputs_;
  std::vector<std::vector<ScheduledCall>> outputs_;
  std::vector<std::vector<ScheduledCall>> updates_;
  std::vector<ScheduledCall> continuous_outputs_;
  std::vector<ScheduledCall> minor_outputs_;
  std::vector<std::unique_ptr<ScalarKernel>> kernels_;  ///< what the lists' kernel calls run
  std::vector<ScheduledCall> derivatives_;
  std::vector<ScheduledCall> derivatives_after_minor_outputs_;
  bool read_by_minor_steps(int b, int port) const;
  /// (block, output port) pairs read by the blocks of the minor steps, sorted.
  std::vector<std::pair<int, int>> minor_reads_;
};

}  // namespace tandem
