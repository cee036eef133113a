#pragma once
/// The block API: what a block declares (ports, states, sample time, feed-through) and the
/// hooks the simulator calls. A block is built once from its parameters and is constant after;
/// its values live in a Context (the Drake model).

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "tandem/context.hpp"
#include "tandem/report.hpp"
#include "tandem/sample_time.hpp"
#include "tandem/scalar_operation.hpp"
#include "tandem/zero_crossing.hpp"

namespace tandem {

/// Width of a port that takes its width from the wiring (resolved by the compiler).
inline constexpr int kInheritedWidth = -1;

class BlockDeclaration;
class Parameters;

/// A declared input or output port (see BlockDeclaration::input).
struct PortDeclaration {
  std::string name;
  int width = 1;                   ///< number of doubles, or kInheritedWidth
  bool direct_feedthrough = true;  ///< inputs only: output() reads this input
  std::string doc;                 ///< what the signal is, with its unit
  std::string width_doc;           ///< the width as documented ("3", "w", "m", "widths[i]")
  /// Non-empty for a port the block has only with some parameters (the constructor adds it
  /// with Block::add_input): when it has it, as documented ("with reset").
  std::string condition;
  /// The signal's unit ("rad/s"), or one per element separated by ", " ("rad, m, m"); "" where
  /// the block does not know it (a gain's output has its input's). Plots label axes with it.
  std::string unit_text;

  /// Sets the unit (unit_text).
  PortDeclaration& unit(std::string text) {
    unit_text = std::move(text);
    return *this;
  }
  /// Marks an input that output() does not read (only update() or derivatives() do), so that
  /// it does not count toward algebraic loops.
  PortDeclaration& no_feedthrough() {
    direct_feedthrough = false;
    return *this;
  }
  /// Marks a port the block has only when `when` holds (documented so); the constructor adds
  /// it with Block::add_input or Block::add_output.
  PortDeclaration& only_with(std::string when) {
    condition = std::move(when);
    return *this;
  }
};

/// Base class of every block. A block class declares its type once in
/// `static void declare(BlockDeclaration&)` (ports, parameters, documentation); its
/// constructor, taking `const Parameters& p`, begins with `p.configure(*this)`, declares its
/// states and sets what the declaration leaves open (widths, family sizes). It implements
/// output(); stateful blocks implement derivatives() or update().
class Block {
 public:
  virtual ~Block() = default;

  /// Sets initial continuous and discrete states. Called once before the first step.
  virtual void initialize(const Context& context) const { (void)context; }
  /// Computes the outputs from inputs, states and time. Called at every hit of the block's
  /// rate and, for continuous blocks, at every minor step of the solver.
  virtual void output(const Context& context) const = 0;
  /// Advances the discrete state, after all outputs of the tick have been computed and logged.
  virtual void update(const Context& context) const { (void)context; }
  /// Writes the derivative of the continuous state.
  virtual void derivatives(const Context& context) const { (void)context; }

  /// Fills g[0 .. zero_crossing_count()) with the block's zero-crossing functions at the
  /// context's time and state (zero_crossing.hpp). Called at the ends of integration steps
  /// and while an event is located, after the continuous outputs; must not change anything.
  virtual void zero_crossings(const Context& context, double* g) const {
    (void)context;
    (void)g;
  }
  /// Handles the crossings of the block's functions at the located time context.time():
  /// `crossed[i]` is +1 where function i crossed rising, -1 falling, 0 where it did not. It may
  /// reset the block's continuous states (Context::reset_continuous_state), change its discrete
  /// state or mode, or end the run (Context::request_stop). The simulator then restarts the
  /// solver there and integrates the rest of the tick.
  virtual void handle_event(const Context& context, const int* crossed) const {
    (void)context;
    (void)crossed;
  }

  /// For a block with modes switched at its events (a limit held, a relay on, stuck friction):
  /// corrects a mode that no longer fits its inputs, after every handle_event of an instant
  /// (with the outputs computed again) and at each tick before integrating. Another block's
  /// event may have made it so (a bouncing ball's velocity reset as its height reaches the
  /// floor), or the start. Called only for blocks with zero crossings.
  virtual void settle(const Context& context) const { (void)context; }

  /// Adds the block's results of the run (metrics, counts) to `report`; called once when the
  /// run ends. Most blocks report nothing.
  virtual void report(const Context& context, Report& report) const {
    (void)context;
    (void)report;
  }

  /// For a block whose output(), with every port one element wide, is one elementary operation
  /// on scalars (a gain, a signed sum, a function of one variable): describes it and returns
  /// true. The simulator may then compute a chain of such blocks on the solver's minor steps in
  /// one kernel that keeps the values in registers between them, with the same operations in
  /// the same order (the same bits). False (the default): the block is always called.
  virtual bool scalar_operation(ScalarOperation& operation) const {
    (void)operation;
    return false;
  }

  /// Resolves inherited port widths given the known ones (kInheritedWidth where unknown).
  /// The default gives every inherited port the width of any known inherited port, which is
  /// right for element-wise blocks. Returns false if the known widths contradict the block.
  virtual bool infer_widths(std::span<int> inputs, std::span<int> outputs) const;
  /// Why infer_widths() refused `inputs`, in the block's terms ("index 2 is out of range for
  /// u of width 2"), or "" to let the compiler list the widths.
  virtual std::string width_error(std::span<const int> inputs) const {
    (void)inputs;
    return "";
  }

  const std::vector<PortDeclaration>& inputs() const {
    return shape_->inputs ? *shape_->inputs : no_ports();
  }
  const std::vector<PortDeclaration>& outputs() const {
    return shape_->outputs ? *shape_->outputs : no_ports();
  }
  int continuous_state_size() const { return shape_->continuous_state_size; }
  /// How many zero-crossing functions the block fills (0: it has no events).
  int zero_crossing_count() const { return shape_->zero_crossing_count; }
  /// The direction of function i: the declared one (the declarations repeated, for an
  /// element-wise block), unless the block's parameters choose it (an integrator's `reset:`).
  virtual CrossingDirection zero_crossing_direction(int i) const;
  /// The name of function i in event reports, for a block whose functions do not follow its
  /// declaration one to one (an FMU's indicators); "" (the default) names it from the
  /// declaration.
  virtual std::string zero_crossing_name(int i) const {
    (void)i;
    return "";
  }
  int discrete_state_size() const { return shape_->discrete_state_size; }
  SampleTime sample_time() const { return shape_->sample_time; }
  /// Whether the constructor configured the block from its declaration.
  bool configured() const { return shape_->declaration != nullptr; }
  /// Whether update() may do something: false when the class registered with register_block
  /// inherits Block's empty update(), so that the simulator does not call it.
  bool has_update() const { return shape_->has_update; }
  /// Overrides the declared sample time (the common `period:` parameter).
  void set_sample_time(SampleTime sample_time) { shape_->sample_time = sample_time; }

 protected:
  /// Sets the width of declared input `port` (an index into inputs()).
  void set_input_width(int port, int width);
  void set_output_width(int port, int width);
  /// Sets whether output() reads declared input `port` when that depends on the parameters
  /// (a state-space model with D = 0 does not).
  void set_input_feedthrough(int port, bool direct_feedthrough);
  /// Adds `count` members to the declared input family (`u1`..`u<count>`) of width `width`.
  void declare_input_family(int count, int width = kInheritedWidth);
  void declare_output_family(int count, int width = kInheritedWidth);
  void declare_continuous_state(int size) { shape_->continuous_state_size = size; }
  /// Uses `count` zero-crossing functions (the declared ones, repeated per element for an
  /// element-wise block); 0 (the default) leaves the block without events, at no cost.
  void declare_zero_crossings(int count) { shape_->zero_crossing_count = count; }
  /// Adds the declared conditional input `name` (PortDeclaration::only_with) after the ports
  /// the block has so far; returns its index.
  int add_input(const std::string& name);
  int add_output(const std::string& name);
  /// Adds an input that the block's parameters name (an FMU's variables, say) rather than its
  /// declaration, after the ports the block has so far; returns its index.
  int add_input(PortDeclaration port);
  int add_output(PortDeclaration port);
  void declare_discrete_state(int size) { shape_->discrete_state_size = size; }

 private:
  friend class Parameters;
  friend void mark_update_empty(Block& block);
  /// Takes the ports of `declaration` (Parameters::configure).
  void adopt(const BlockDeclaration& declaration);
  static const std::vector<PortDeclaration>& no_ports();
  /// The inputs (or outputs) of this block alone, copied from the shared list the first time
  /// they change.
  std::vector<PortDeclaration>& own(bool outputs);

  /// What the compiler asks of a block, kept apart from it: the step loop touches only the
  /// object's first bytes (its vtable pointer and the derived class's members), so in a large
  /// diagram each block costs one cache line instead of four.
  /// A block's own copies of its ports (see Shape).
  struct OwnPorts {
    std::vector<PortDeclaration> inputs, outputs;
    bool own_inputs = false, own_outputs = false;
  };
  struct Shape {
    const BlockDeclaration* declaration = nullptr;
    // The ports: while they are as declared (with a port family's members), a list shared by
    // the blocks of the type (BlockDeclaration::shared_inputs(), which the declaration keeps
    // as long as it lives, as a block needs it to); `own` holds a block's own copy once it
    // changed a width or a feed-through, and `inputs`/`outputs` then point at it. Plain
    // pointers: a large diagram keeps one Shape a block.
    const std::vector<PortDeclaration>* inputs = nullptr;
    const std::vector<PortDeclaration>* outputs = nullptr;
    std::unique_ptr<OwnPorts> own;
    int continuous_state_size = 0;
    int discrete_state_size = 0;
    int zero_crossing_count = 0;
    SampleTime sample_time = SampleTime::inherited();
    bool has_update = true;
  };
  std::unique_ptr<Shape> shape_ = std::make_unique<Shape>();
};

/// Records that `block`'s update() is Block's empty one (register_block does, from the class).
inline void mark_update_empty(Block& block) { block.shape_->has_update = false; }

}  // namespace tandem
