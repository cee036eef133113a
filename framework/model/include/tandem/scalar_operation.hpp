#pragma once
/// What a block's output is when it is one elementary operation on scalars: the description a
/// gain, a signed sum, a product, a copy (a zero-order hold's sample), a function of one variable
/// or an integrator gives of itself
/// (Block::scalar_operation),
/// from which the simulator fuses chains of such blocks into one kernel on the solver's minor
/// steps (framework/run/src/scalar_kernel.hpp).

namespace tandem {

/// One elementary operation y = f(u1, ..., un) on one-element ports, stated so that a kernel
/// performs exactly the block's own floating-point operations, in its order.
struct ScalarOperation {
  enum class Kind {
    kScale,      ///< y = factor * u1
    kCopy,       ///< y = u1, copied (not 1 * u1: with denormals flushed to zero they differ)
    kFunction,   ///< y = function(u1)
    kSignedSum,  ///< y = signs[0] * u1, then y += signs[i] * u(i+1) for i = 1 .. n-1, in order
    kProduct,    ///< y = u1, then y *= u(i+1) for i = 1 .. n-1, in order
    kState,      ///< y = the block's continuous state, one element; output() reads no input
  };
  Kind kind = Kind::kScale;
  double factor = 1.0;
  double (*function)(double) = nullptr;
  /// kSignedSum: n signs (+1 or -1), owned by the block, which outlives the kernel.
  const double* signs = nullptr;
  /// n: the number of inputs output() reads (1 for kScale, kCopy and kFunction, 0 for kState).
  int input_count = 1;
  /// kState: derivatives() writes input 1 as the state's derivative (an integrator, x' = u),
  /// which a kernel may then do itself.
  bool derivative_is_input = false;
};

}  // namespace tandem
