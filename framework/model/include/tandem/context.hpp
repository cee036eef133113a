#pragma once
/// The run-time values one block sees: its inputs, outputs and states, and the time. A block is
/// constant once built; everything that changes while it runs lives behind its Context.

#include <Eigen/Core>
#include <cstdint>

namespace tandem {

/// A slice of one of the simulator's contiguous buffers.
struct Span {
  double* data = nullptr;
  int size = 0;
};

/// Values shared by every block's Context during one evaluation: the time and where the
/// continuous state and its derivative currently are (the solver may hand over its own vectors).
struct EvaluationPoint {
  double time = 0.0;              ///< s
  const double* state = nullptr;  ///< continuous state of the whole diagram
  double* derivative = nullptr;   ///< its time derivative, written by derivatives()
  bool stop_requested = false;    ///< set by a block to end the run after this step
  /// True while a solver's minor step (an RK stage, an implicit residual) computes outputs.
  bool minor_step = false;
};

/// One block's view of the run-time values. Maps are created on demand and never allocate.
class Context {
 public:
  using ConstVector = Eigen::Map<const Eigen::VectorXd>;
  using Vector = Eigen::Map<Eigen::VectorXd>;

  Context() = default;
  Context(EvaluationPoint* point, const Span* inputs, const Span* outputs, int state_offset,
          int state_size, Span discrete_state, double period)
      : point_(point),
        inputs_(inputs),
        outputs_(outputs),
        state_offset_(state_offset),
        state_size_(state_size),
        discrete_state_(discrete_state),
        period_(period) {}

  /// Simulation time, s.
  double time() const { return point_->time; }
  /// The block's sample period, s (the base step for continuous and inherited blocks).
  double period() const { return period_; }

  /// Input port `port` (in declaration order), read from its driver's output slice.
  ConstVector input(int port) const { return {inputs_[port].data, inputs_[port].size}; }
  /// Output port `port`; written by Block::output().
  Vector output(int port) const { return {outputs_[port].data, outputs_[port].size}; }
  /// Input `port` as a vector of N elements known when the block is compiled (the port must be
  /// declared with width N): a fixed-size view, which copies and computes without the loops
  /// over a run-time size that input(port) costs.
  template <int N>
  Eigen::Map<const Eigen::Matrix<double, N, 1>> input(int port) const {
    return Eigen::Map<const Eigen::Matrix<double, N, 1>>(inputs_[port].data);
  }
  /// Output `port` as a fixed-size view of N elements (declared width N), as input<N>().
  template <int N>
  Eigen::Map<Eigen::Matrix<double, N, 1>> output(int port) const {
    return Eigen::Map<Eigen::Matrix<double, N, 1>>(outputs_[port].data);
  }
  /// Width of input `port` as compiled; a block can take a scalar path when it is 1.
  int input_width(int port) const { return inputs_[port].size; }
  /// First element of input `port` (its only one when input_width(port) == 1): cheaper than
  /// input(port)(0), which builds a map.
  double scalar_input(int port) const { return inputs_[port].data[0]; }
  /// First element of output `port`, writable.
  double& scalar_output(int port) const { return outputs_[port].data[0]; }
  /// Whether output `port` is read now. Always at a major step; in a solver's minor step only
  /// if a block there (a derivative, a zero-crossing function, or a block feeding them) reads
  /// it. An output() may skip the ports that are not: their values are kept from the major
  /// step, and nothing reads them before the next one computes every port again. A block
  /// whose own derivatives() or zero_crossings() read one of its outputs must compute that
  /// output regardless.
  bool output_needed(int port) const {
    return !point_->minor_step || port >= 32 || ((minor_reads_ >> port) & 1u) != 0;
  }
  /// Sets which outputs (bit p: port p) the minor steps read; ports from 32 on always count as
  /// read. Set by the simulator; every output is read by default.
  void set_minor_reads(std::uint32_t ports) { minor_reads_ = ports; }

  /// Continuous state of this block.
  /// The evaluation this context reads its time and states from, one for all of a run's
  /// contexts (the simulator's kernels read the state through it).
  const EvaluationPoint& evaluation_point() const { return *point_; }
  /// Where the block's continuous states start in the run's state vector.
  int state_offset() const { return state_offset_; }
  ConstVector continuous_state() const { return {point_->state + state_offset_, state_size_}; }
  /// The continuous state as a fixed-size view of N elements (the block declares N states).
  template <int N>
  Eigen::Map<const Eigen::Matrix<double, N, 1>> continuous_state() const {
    return Eigen::Map<const Eigen::Matrix<double, N, 1>>(point_->state + state_offset_);
  }
  /// Time derivative of the continuous state; written by Block::derivatives().
  Vector derivative() const { return {point_->derivative + state_offset_, state_size_}; }
  /// The derivative as a fixed-size view of N elements (the block declares N states).
  template <int N>
  Eigen::Map<Eigen::Matrix<double, N, 1>> derivative() const {
    return Eigen::Map<Eigen::Matrix<double, N, 1>>(point_->derivative + state_offset_);
  }
  /// Writable continuous state; valid only in Block::initialize().
  Vector initial_continuous_state() const {
    return {const_cast<double*>(point_->state) + state_offset_, state_size_};
  }

  /// Writable continuous state of this block; valid only in Block::handle_event(), where a
  /// block resets its states (a bouncing ball's velocity, an integrator at its limit).
  Vector reset_continuous_state() const {
    return {const_cast<double*>(point_->state) + state_offset_, state_size_};
  }

  /// Asks the simulator to end the run after the current major step (like Simulink's Stop).
  void request_stop() const { point_->stop_requested = true; }

  /// Discrete state of this block; read by output(), written by update() and initialize().
  Vector discrete_state() const { return {discrete_state_.data, discrete_state_.size}; }

 private:
  EvaluationPoint* point_ = nullptr;
  const Span* inputs_ = nullptr;
  const Span* outputs_ = nullptr;
  int state_offset_ = 0;
  int state_size_ = 0;
  std::uint32_t minor_reads_ = ~std::uint32_t{0};
  Span discrete_state_;
  double period_ = 0.0;
};

}  // namespace tandem
