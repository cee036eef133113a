#pragma once
/// relay: an on/off switch with hysteresis, element-wise.

#include <tandem/plugin.hpp>

namespace example {

/// Switches on when its input reaches `on_point` and off when it falls to `off_point`; in
/// between it keeps its previous state (hysteresis), so a noisy input near one threshold does
/// not make it chatter. It starts off. Discrete, at the base step unless `period:` is given.
/// Ports: input `u` (width), output `y` (width): `on_value` or `off_value`.
/// Parameters: `on_point` (number, in units of u), `off_point` (number, <= on_point),
/// `on_value` (number, default 1), `off_value` (number, default 0), `width` (integer,
/// default 1).
class Relay final : public tandem::Block {
 public:
  explicit Relay(const tandem::Parameters& p)
      : on_point_(p.number("on_point")),
        off_point_(p.number("off_point")),
        on_value_(p.number("on_value", 1.0)),
        off_value_(p.number("off_value", 0.0)) {
    if (off_point_ > on_point_)
      p.fail("off_point", "must not be above on_point (the band between them is the hysteresis)");
    const int width = p.integer("width", 1);
    if (width < 1) p.fail("width", "must be at least 1");
    declare_input("u", width);
    declare_output("y", width);
    declare_discrete_state(width);  // 1 where on, 0 where off
    set_sample_time(tandem::SampleTime::discrete());
  }

  static tandem::BlockInfo info() {
    return {"relay",
            "on/off with hysteresis: on at u >= on_point, off at u <= off_point",
            {{"u", "width", "input"}},
            {{"y", "width", "on_value or off_value"}},
            {{"on_point", "number", "", "input at or above which the relay switches on"},
             {"off_point", "number", "", "input at or below which it switches off (<= on_point)"},
             {"on_value", "number", "1", "output when on"},
             {"off_value", "number", "0", "output when off"},
             {"width", "integer", "1", "number of elements"}}};
  }

  void initialize(const tandem::Context& c) const override { c.discrete_state().setZero(); }

  void output(const tandem::Context& c) const override {
    const auto u = c.input(0);
    const auto on = c.discrete_state();
    auto y = c.output(0);
    for (Eigen::Index i = 0; i < u.size(); ++i)
      y(i) = switched_on(u(i), on(i) != 0.0) ? on_value_ : off_value_;
  }

  void update(const tandem::Context& c) const override {
    const auto u = c.input(0);
    auto on = c.discrete_state();
    for (Eigen::Index i = 0; i < u.size(); ++i) on(i) = switched_on(u(i), on(i) != 0.0) ? 1 : 0;
  }

 private:
  /// The state after seeing `u`, given the state before.
  bool switched_on(double u, bool was_on) const {
    if (u >= on_point_) return true;
    if (u <= off_point_) return false;
    return was_on;
  }

  double on_point_;
  double off_point_;
  double on_value_;
  double off_value_;
};

}  // namespace example
