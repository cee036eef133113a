/// integrator: x' = u, y = x, with x(0) = x0; optionally saturating between `lower` and `upper`
/// and reset by a signal, both located inside the step as zero crossings.

#include <algorithm>
#include <cmath>
#include <limits>

#include "../parameter_helpers.hpp"
#include "tandem/registry.hpp"

namespace tandem::blocks {

/// Integrates its input over time, element-wise. The output is the state, so no input is
/// direct feed-through (an integrator breaks algebraic loops).
///
/// With `lower` or `upper` it saturates: an element that reaches a limit is held there (its
/// derivative is 0) while u pushes outward, and leaves as soon as u turns back. With `reset:`
/// it has inputs `reset` and `x_reset`: when `reset` crosses zero in that direction, the state
/// takes the value of `x_reset` (within the limits). Reaching a limit, leaving it and a reset
/// are events, located inside the base step (zero crossings), so that no step straddles them.
class Integrator final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("integrator").summary("x' = u, y = x, x(0) = x0; optional limits and reset");
    d.input("u", "width", "rate of change of y, units of y per s").no_feedthrough();
    d.input("reset", "width", "the state is reset when this crosses zero in the `reset:` direction")
        .no_feedthrough()
        .only_with("with reset:");
    d.input("x_reset", "width", "the value the state takes at a reset, units of y")
        .no_feedthrough()
        .only_with("with reset:");
    d.output("y", "width", "the integral");
    declare_initial_state(d);
    d.vector("lower").optional("none").doc(
        "lower limit of y (one value for every element, or one each): held there while u < 0");
    d.vector("upper").optional("none").doc("upper limit of y: held there while u > 0");
    d.string("reset")
        .one_of({"none", "rising", "falling", "either"})
        .default_value("none")
        .doc("reset the state to x_reset when the reset input crosses zero this way");
    d.zero_crossing("lower", CrossingDirection::kFalling,
                    "y - lower, falling: y reaches the lower limit; at it, -u: u turns back");
    d.zero_crossing("upper", CrossingDirection::kFalling,
                    "upper - y, falling: y reaches the upper limit; at it, u: u turns back");
    d.zero_crossing("reset", CrossingDirection::kEither,
                    "the reset input, crossing in the `reset:` direction: x = x_reset");
  }

  explicit Integrator(const Parameters& p) : x0_(initial_state(p)) {
    p.configure(*this);
    const int n = static_cast<int>(x0_.size());
    lower_ = limit(p, "lower", n);
    upper_ = limit(p, "upper", n);
    for (int i = 0; i < n; ++i) {
      if (lower_(i) > upper_(i))
        p.fail("lower", "element " + std::to_string(i) + ": lower (" + format_number(lower_(i)) +
                            ") must not exceed upper (" + format_number(upper_(i)) + ")");
      if (x0_(i) < lower_(i) || x0_(i) > upper_(i))
        p.fail("x0", "element " + std::to_string(i) + " (" + format_number(x0_(i)) +
                         ") is outside [lower, upper]");
    }
    const std::string reset = p.string("reset");
    reset_direction_ = reset == "rising"    ? CrossingDirection::kRising
                       : reset == "falling" ? CrossingDirection::kFalling
                                            : CrossingDirection::kEither;
    resets_ = reset != "none";
    limited_ = lower_.array().isFinite().any() || upper_.array().isFinite().any();
    set_input_width(0, n);
    if (resets_) {
      set_input_width(add_input("reset"), n);
      set_input_width(add_input("x_reset"), n);
    }
    set_output_width(0, n);
    declare_continuous_state(n);
    if (limited_) declare_discrete_state(n);
    if (limited_ || resets_) declare_zero_crossings(3 * n);
    scalar_ = n == 1 && !limited_;
    set_sample_time(SampleTime::continuous());
  }

  void initialize(const Context& c) const override {
    c.initial_continuous_state() = x0_;
    if (!limited_) return;
    // The mode of each element: 0 free, +1 held at the upper limit, -1 at the lower.
    auto mode = c.discrete_state();
    for (Eigen::Index i = 0; i < x0_.size(); ++i)
      mode(i) = x0_(i) >= upper_(i) ? 1.0 : x0_(i) <= lower_(i) ? -1.0 : 0.0;
  }
  void output(const Context& c) const override {
    if (scalar_) {
      c.scalar_output(0) = c.continuous_state()(0);
    } else {
      c.output(0) = c.continuous_state();
    }
  }
  bool scalar_operation(ScalarOperation& operation) const override {
    if (!scalar_ || resets_) return false;  // y = x and x' = u exactly then
    operation.kind = ScalarOperation::Kind::kState;
    operation.input_count = 0;
    operation.derivative_is_input = true;
    return true;
  }
  void derivatives(const Context& c) const override {
    if (scalar_) {
      c.derivative()(0) = c.scalar_input(0);
      return;
    }
    if (!limited_) {
      c.derivative() = c.input(0);
      return;
    }
    const auto mode = c.discrete_state();
    const auto u = c.input(0);
    auto dx = c.derivative();
    for (Eigen::Index i = 0; i < u.size(); ++i) dx(i) = held(mode(i), u(i)) ? 0.0 : u(i);
  }
  /// A mode left stale (x0 at a limit, or the input reset by another block's event at the
  /// instant this one reached its limit, so that it points inward): free.
  void settle(const Context& c) const override {
    if (!limited_) return;
    auto mode = c.discrete_state();
    const auto u = c.input(0);
    for (Eigen::Index i = 0; i < u.size(); ++i)
      if ((mode(i) > 0 && u(i) < 0.0) || (mode(i) < 0 && u(i) > 0.0)) mode(i) = 0.0;
  }

  CrossingDirection zero_crossing_direction(int i) const override {
    return i % 3 == 2 ? reset_direction_ : CrossingDirection::kFalling;
  }

  // Each function belongs to one mode, so that a step that overshoots a limit still sees its
  // function change sign: free, y - lower and upper - y; held at a limit, the input that would
  // take it away (-u at the lower, u at the upper).
  void zero_crossings(const Context& c, double* g) const override {
    const auto x = c.continuous_state();
    const auto u = c.input(0);
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      double* element = g + 3 * i;
      const double mode = limited_ ? c.discrete_state()(i) : 0.0;
      // An infinite limit is never reached: a constant that never crosses.
      const bool at_lower = mode < 0;
      const bool at_upper = mode > 0;
      element[0] = !std::isfinite(lower_(i)) || at_upper ? 1.0
                   : at_lower                            ? -u(i)
                                                         : x(i) - lower_(i);
      element[1] = !std::isfinite(upper_(i)) || at_lower ? 1.0 : at_upper ? u(i) : upper_(i) - x(i);
      element[2] = resets_ ? c.input(1)(i) : 1.0;
    }
  }

  void handle_event(const Context& c, const int* crossed) const override {
    auto x = c.reset_continuous_state();
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      const int* element = crossed + 3 * i;
      double mode = limited_ ? c.discrete_state()(i) : 0.0;
      if (element[2] != 0) {
        x(i) = std::clamp(c.input(2)(i), lower_(i), upper_(i));
        mode = x(i) >= upper_(i) ? 1.0 : x(i) <= lower_(i) ? -1.0 : 0.0;
      } else if (element[1] != 0) {
        // Held there, u turned back: free again. Else reached: held exactly at the limit
        // (located to the tolerance).
        const bool leaving = mode > 0;
        if (!leaving) x(i) = upper_(i);
        mode = leaving ? 0.0 : 1.0;
      } else if (element[0] != 0) {
        const bool leaving = mode < 0;
        if (!leaving) x(i) = lower_(i);
        mode = leaving ? 0.0 : -1.0;
      }
      if (limited_) c.discrete_state()(i) = mode;
    }
  }

 private:
  /// Whether element i is held at a limit: in that mode (where the event put the state
  /// exactly), with u pushing outward.
  static bool held(double mode, double u) { return (mode > 0 && u > 0.0) || (mode < 0 && u < 0.0); }

  /// Limit `name`: one value for every element, or one per element.
  static Eigen::VectorXd limit(const Parameters& p, const std::string& name, int n) {
    const double none = name == "lower" ? -std::numeric_limits<double>::infinity()
                                        : std::numeric_limits<double>::infinity();
    if (!p.has(name)) return Eigen::VectorXd::Constant(n, none);
    const Eigen::VectorXd given = p.vector(name);
    if (given.size() == 1) return Eigen::VectorXd::Constant(n, given(0));
    if (given.size() != n)
      p.fail(name, "has " + std::to_string(given.size()) + " elements but the integrator has " +
                       std::to_string(n) + " (give one value for all)");
    return given;
  }

  Eigen::VectorXd x0_;
  Eigen::VectorXd lower_, upper_;
  CrossingDirection reset_direction_ = CrossingDirection::kEither;
  bool resets_ = false;
  bool limited_ = false;  ///< a finite limit somewhere
  bool scalar_ = false;   ///< one state without limits: no maps in the step loop
};

TANDEM_REGISTER_BLOCK(Integrator)

}  // namespace tandem::blocks
