#pragma once
// Scalar blocks (gains, sums, products, functions of one variable, integrators' outputs) computed
// by one kernel instead of one virtual call each. Each block stores its output and the next one
// loads it; at every RK stage those hops through memory lie on the path from the state to its
// derivative. The kernel keeps the value that flows down a chain of blocks in a register,
// performs the blocks' own operations in their order (the same bits) and still stores every
// output, so that what the other blocks, the log and the metrics read is unchanged. On the
// minor steps it also writes an integrator's derivative from the register.

#include <memory>
#include <vector>

#include "tick_schedule.hpp"

namespace tandem {

/// The blocks of one or more chains, as steps in execution order: a step whose `chain_port` is
/// not -1 reads the previous step's output there from a register.
class ScalarKernel {
 public:
  /// One input of a step read from memory, with its sign (signed sums; 1 otherwise). The
  /// kernel multiplies by it as the sum block does: a flip of the sign bit would differ from
  /// -1 * u for a NaN (x86 keeps a NaN operand's sign) and, with denormals treated as zero
  /// (which a library built with -ffast-math may set), for a denormal.
  struct Operand {
    const double* value = nullptr;
    double sign = 1.0;
  };
  /// What a step computes: its operation, with its input `chain_port` carried or all loaded.
  /// One code for each, chosen when the step is added, so that the loop tests nothing else (an
  /// indirect call per step instead was slower: its targets change at every step).
  enum class Code : unsigned char {
    kScaleCarried,
    kScaleLoaded,
    kCopyCarried,
    kCopyLoaded,
    kFunctionCarried,
    kFunctionLoaded,
    kSumCarried,
    kSumLoaded,
    kSumOfTwoLoaded,  ///< the commonest sum, u1 +- u2, without the loop
    kProductCarried,
    kProductLoaded,
    kState,              ///< the output is (*state)[index]
    kDerivativeCarried,  ///< (*derivative)[index] = the previous step's output; no output
  };
  /// One block of the kernel (or, for kDerivativeCarried, an integrator's derivative).
  struct Step {
    Code code = Code::kScaleLoaded;
    int chain_port = -1;  ///< the input that is the previous step's output (-1: none)
    int first_operand = 0;
    int operand_count = 0;
    /// The loaded input of a scale, a copy or a function (its only operand), kept in the step
    /// so that the loop reads it without the operand list.
    const double* value = nullptr;
    double factor = 1.0;
    double (*function)(double) = nullptr;
    double* output = nullptr;
    /// kState and kDerivativeCarried: where the run's state vector (or its derivative) is at
    /// this evaluation (EvaluationPoint), and the element.
    const double* const* state = nullptr;
    double* const* derivative = nullptr;
    int index = 0;
  };

  /// Appends a block of operation `operation` (not kState) whose inputs are at
  /// `inputs[0..n)` and output at `output`; its input `chain_port` is the previous step's
  /// output (-1: none, every input is loaded).
  void add(const ScalarOperation& operation, const double* const* inputs, double* output,
           int chain_port);
  /// Appends a block whose output at `output` is element `index` of the vector `*state` points
  /// at when the kernel computes (kState).
  void add_state(const double* const* state, int index, double* output);
  /// Appends the write of the previous step's output to element `index` of `*derivative`.
  void add_derivative(double* const* derivative, int index);

  /// Computes every step in order, storing each output.
  void compute() const;

  const std::vector<Step>& steps() const { return steps_; }
  const std::vector<Operand>& operands() const { return operands_; }

 private:
  std::vector<Step> steps_;
  std::vector<Operand> operands_;
};

/// Computes what `call` stands for in a list of outputs: its kernel's steps, or its block's
/// output().
inline void compute_output(const ScheduledCall& call) {
  if (call.kernel != nullptr)
    call.kernel->compute();
  else
    call.block->output(*call.context);
}

/// Replaces, in `calls` (a list of output calls in execution order), each run of two or more
/// fusable blocks by one call of a ScalarKernel appended to `kernels`. A block is fusable when
/// it describes its output as a ScalarOperation, has no discrete state, events or update(),
/// one output, every port one element wide and runs at every call of the list. Blocks are
/// first gathered into chains, where the next block reads the previous one's output: a block
/// moves to the place of its chain's last block only when no call between reads its output, so
/// the order stays one the wires allow (checked again at the end; if not, `calls` is left as it
/// is).
///
/// With `derivatives` (for the minor steps' list: the blocks whose derivatives() the solver
/// needs), a kernel also writes the derivative of each of those blocks that describes it as its
/// input, right after the step that computes that input; returns the indices
/// (ScheduledCall::index) of the blocks whose derivatives the kernels write.
std::vector<int> fuse_scalar_blocks(std::vector<ScheduledCall>& calls,
                                    std::vector<std::unique_ptr<ScalarKernel>>& kernels,
                                    const std::vector<ScheduledCall>* derivatives = nullptr);

}  // namespace tandem
