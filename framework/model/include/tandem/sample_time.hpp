#pragma once
/// When a block runs: continuously (at every major and minor step), at a discrete period, once
/// (constant), or at the rate of whatever drives it (inherited, resolved by the compiler).

namespace tandem {

/// The sample time a block declares. A discrete period is in seconds and must be an integer
/// multiple of the diagram's base step; a period of 0 for a discrete block means the base step.
struct SampleTime {
  enum class Kind { kContinuous, kDiscrete, kConstant, kInherited };

  Kind kind = Kind::kInherited;
  double period = 0.0;  ///< s; only for kDiscrete (0 = the base step)

  static SampleTime continuous() { return {Kind::kContinuous, 0.0}; }
  static SampleTime discrete(double period_s = 0.0) { return {Kind::kDiscrete, period_s}; }
  static SampleTime constant() { return {Kind::kConstant, 0.0}; }
  static SampleTime inherited() { return {Kind::kInherited, 0.0}; }
};

}  // namespace tandem
