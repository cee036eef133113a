#pragma once
/// diagrams/examples/impedance_friction.yaml written by hand: the same equations in one step
/// function, with the same classical RK4 at the same step as the solver `ode4`, and no
/// framework. It is the floor the framework's run of that diagram is measured against
/// (tools/bench/bench_simulator.cpp, BM_ImpedanceFrictionDirect) and, to rounding, the same
/// trajectory (tests/test_minor_steps.cpp).
///
///   m v' = F_ctrl + F_push - Fc tanh(v / vs) - b v,   x' = v,
///   F_ctrl = K (x_d(t_k) - x(t_k)) + D (v_d(t_k) - v(t_k)), held over [t_k, t_k+1).

#include "tandem/embed/diagram_spec.hpp"

namespace tandem::bench {

/// The hand-written loop. Its numbers are read from the diagram's `parameters:` (so that the
/// two cannot drift apart); the push (5 N from 4 s) and the step (1 ms) are the diagram's.
class ImpedanceFrictionDirect {
 public:
  /// Reads m, b, Fc, vs, K, D, A, f from `spec` (the loaded diagram).
  explicit ImpedanceFrictionDirect(const DiagramSpec& spec);

  /// Back to t = 0 at rest.
  void initialize();
  /// One base step of 1 ms: the controller samples, then RK4 integrates the plant.
  void step();

  double position() const { return x_; }                              ///< m
  double velocity() const { return v_; }                              ///< m/s
  double time() const { return static_cast<double>(tick_) * kStep; }  ///< s

 private:
  static constexpr double kStep = 1.0e-3;   ///< s
  static constexpr double kPushTime = 4.0;  ///< s
  static constexpr double kPush = 5.0;      ///< N

  /// v' for velocity `v` under the held forces.
  double acceleration(double v, double held_force) const;

  double m_ = 0, b_ = 0, coulomb_ = 0, velocity_scale_ = 0, stiffness_ = 0, damping_ = 0;
  double amplitude_ = 0, frequency_ = 0;
  double x_ = 0, v_ = 0;
  long tick_ = 0;
};

}  // namespace tandem::bench
