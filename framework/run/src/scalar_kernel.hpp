#pragma once
// Scalar blocks (gains, signed sums, functions of one variable) computed by one kernel instead
// of one virtual call each. Each block stores its output and the next one loads it; at every RK
// stage those hops through memory lie on the path from the state to its derivative. The kernel
// keeps the value that flows down a chain of blocks in a register, performs the blocks' own
// operations in their order (the same bits) and still stores every output, so that what the
// other blocks, the log and the metrics read is unchanged.

#include <memory>
#include <vector>

#include "tick_schedule.hpp"

namespace tandem {

/// The blocks of one or more chains, as steps in execution order: a step whose `chain_port` is
/// not -1 reads the previous step's output there from a register.
class ScalarKernel {
 public:
  /// One input of a step read from memory, with its sign (signed sums; 1 otherwise).
  struct Operand {
    const double* value = nullptr;
    double sign = 1.0;
  };
  /// One block of the kernel.
  struct Step {
    ScalarOperation::Kind kind = ScalarOperation::Kind::kScale;
    int chain_port = -1;  ///< the input that is the previous step's output (-1: none)
    int first_operand = 0;
    int operand_count = 0;
    double factor = 1.0;
    double (*function)(double) = nullptr;
    double* output = nullptr;
  };

  /// Appends a block of operation `operation` whose inputs are at `inputs[0..n)` and output at
  /// `output`; its input `chain_port` is the previous step's output (-1 for the first step).
  void add(const ScalarOperation& operation, const double* const* inputs, double* output,
           int chain_port);

  /// Computes every step in order, storing each output.
  void compute() const;

  const std::vector<Step>& steps() const { return steps_; }
  const std::vector<Operand>& operands() const { return operands_; }

 private:
  std::vector<Step> steps_;
  std::vector<Operand> operands_;
};

/// Replaces, in `calls` (a list of output calls in execution order), each run of two or more
/// fusable blocks by one call of a ScalarKernel appended to `kernels`. A block is fusable when
/// it describes its output as a ScalarOperation, has no states or events, one output, every
/// port one element wide and runs at every call of the list. Blocks are first gathered into
/// chains, where the next block reads the previous one's output: a block moves to the place of
/// its chain's last block only when no call between reads its output, so the order stays one
/// the wires allow (checked again at the end; if not, `calls` is left as it is).
void fuse_scalar_blocks(std::vector<ScheduledCall>& calls,
                        std::vector<std::unique_ptr<ScalarKernel>>& kernels);

}  // namespace tandem
