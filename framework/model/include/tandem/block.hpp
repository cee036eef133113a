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

  /// Marks an input that output() does not read (only update() or derivatives() do), so that
  /// it does not count toward algebraic loops.
  PortDeclaration& no_feedthrough() {
    direct_feedthrough = false;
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

  /// Adds the block's results of the run (metrics, counts) to `report`; called once when the
  /// run ends. Most blocks report nothing.
  virtual void report(const Context& context, Report& report) const {
    (void)context;
    (void)report;
  }

  /// Resolves inherited port widths given the known ones (kInheritedWidth where unknown).
  /// The default gives every inherited port the width of any known inherited port, which is
  /// right for element-wise blocks. Returns false if the known widths contradict the block.
  virtual bool infer_widths(std::span<int> inputs, std::span<int> outputs) const;

  const std::vector<PortDeclaration>& inputs() const {
    return shape_->inputs ? *shape_->inputs : no_ports();
  }
  const std::vector<PortDeclaration>& outputs() const {
    return shape_->outputs ? *shape_->outputs : no_ports();
  }
  int continuous_state_size() const { return shape_->continuous_state_size; }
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
  void declare_discrete_state(int size) { shape_->discrete_state_size = size; }

 private:
  friend class Parameters;
  friend void mark_update_empty(Block& block);
  /// Takes the ports of `declaration` (Parameters::configure).
  void adopt(const BlockDeclaration& declaration);
  static const std::vector<PortDeclaration>& no_ports();
  /// The ports of this block alone, copied from the shared list the first time they change.
  static std::vector<PortDeclaration>& own(
      std::shared_ptr<const std::vector<PortDeclaration>>& ports,
      std::shared_ptr<std::vector<PortDeclaration>>& owned);

  /// What the compiler asks of a block, kept apart from it: the step loop touches only the
  /// object's first bytes (its vtable pointer and the derived class's members), so in a large
  /// diagram each block costs one cache line instead of four.
  struct Shape {
    const BlockDeclaration* declaration = nullptr;
    // The ports: while they are as declared (with a port family's members), a list shared by
    // the blocks of the type (BlockDeclaration::shared_inputs()); `own_*` holds a block's own
    // copy once it changed a width or a feed-through, and `inputs`/`outputs` then point at it.
    std::shared_ptr<const std::vector<PortDeclaration>> inputs, outputs;
    std::shared_ptr<std::vector<PortDeclaration>> own_inputs, own_outputs;
    int continuous_state_size = 0;
    int discrete_state_size = 0;
    SampleTime sample_time = SampleTime::inherited();
    bool has_update = true;
  };
  std::unique_ptr<Shape> shape_ = std::make_unique<Shape>();
};

/// Records that `block`'s update() is Block's empty one (register_block does, from the class).
inline void mark_update_empty(Block& block) { block.shape_->has_update = false; }

}  // namespace tandem
