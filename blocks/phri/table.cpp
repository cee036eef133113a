/// table: the carried object, planar rigid body of eq. 1 with Coulomb friction at its feet.

#include <algorithm>
#include <vector>

#include "control_parameters.hpp"
#include "table_dynamics.hpp"
#include "table_stick_slip.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Plant of eq. 1: M_c x_c'' + f_c(x_c') = u_c with u_c = G_1 u_1 + G_2 u_2 (eq. 3): the
/// human's planar force at grasp 1 and the full wrench the robot's wrist applies at grasp 2.
/// Friction is the regularised Coulomb law of table_friction.hpp, or, with `friction_model:
/// karnopp`, exact Coulomb friction with sticking, switched at located events
/// (table_stick_slip.hpp). The inputs act only through the state (no direct feed-through).
/// Continuous.
class Table final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("table").summary("carried table: M_c x'' + f_c(x') = G_1 u_1 + G_2 u_2 (eq. 1, 3)");
    d.input("human", 2, "human's force at its grasp (N), inertial").no_feedthrough();
    d.input("robot", 3, "robot's wrench at its grasp (N m, N, N), inertial").no_feedthrough();
    d.output("pose", 3, "(phi rad, x m, y m)").unit("rad, m, m");
    d.output("velocity", 3, "(phi' rad/s, x' m/s, y' m/s)").unit("rad/s, m/s, m/s");
    declare_table(d);
    declare_grasp_human(d);
    declare_grasp_robot(d);
    d.vector("x0")
        .default_value(std::vector<double>{0.0, 0.0, 0.0})
        .unit("rad, m, m")
        .size(3)
        .doc("initial pose");
    d.vector("v0")
        .default_value(std::vector<double>{0.0, 0.0, 0.0})
        .unit("rad/s, m/s, m/s")
        .size(3)
        .doc("initial velocity");
    d.string("friction_model")
        .one_of({"regularised", "karnopp"})
        .default_value("regularised")
        .doc("regularised Coulomb (smooth, no events) or karnopp: stick-slip at located events");
    d.number("friction_static")
        .unit("N")
        .non_negative()
        .optional("friction_force")
        .doc("karnopp: the static limit of the planar force (breakaway)");
    d.number("friction_static_torque")
        .unit("N m")
        .non_negative()
        .optional("friction_torque")
        .doc("karnopp: the static limit of the torque");
    d.zero_crossing("slide", CrossingDirection::kRising,
                    "karnopp, stuck: |planar force| - static limit: the table slides");
    d.zero_crossing("stop", CrossingDirection::kFalling,
                    "karnopp, sliding: the velocity along its direction: the table stops");
    d.zero_crossing("turn", CrossingDirection::kRising,
                    "karnopp, not turning: |torque| - static limit: the table turns");
    d.zero_crossing("rest", CrossingDirection::kFalling,
                    "karnopp, turning: the turn rate along its sense: the table stops turning");
  }

  explicit Table(const Parameters& p)
      : dynamics_{read_table_mass(p), read_grasp_human(p), read_grasp_robot(p),
                  read_table_friction(p)},
        x0_(fixed_vector<3>(p, "x0")),
        v0_(fixed_vector<3>(p, "v0")) {
    p.configure(*this);
    declare_continuous_state(6);
    stick_slip_ = p.string("friction_model") == "karnopp";
    if (stick_slip_) {
      const TableFriction& coulomb = dynamics_.friction;
      karnopp_.force = coulomb.force;
      karnopp_.torque = coulomb.torque;
      karnopp_.static_force =
          p.has("friction_static") ? p.number("friction_static") : coulomb.force;
      karnopp_.static_torque =
          p.has("friction_static_torque") ? p.number("friction_static_torque") : coulomb.torque;
      if (karnopp_.static_force < karnopp_.force)
        p.fail("friction_static", "must not be below friction_force (the sliding friction)");
      if (karnopp_.static_torque < karnopp_.torque)
        p.fail("friction_static_torque", "must not be below friction_torque");
      declare_discrete_state(kStates);
      declare_zero_crossings(4);
    }
    set_sample_time(SampleTime::continuous());
  }

  void initialize(const Context& c) const override {
    auto x = c.initial_continuous_state();
    x.head<3>() = x0_;
    x.tail<3>() = v0_;
    if (!stick_slip_) return;
    auto s = c.discrete_state();
    const Vector2 v = v0_.tail<2>();
    s(kSliding) = v.norm() > 0.0 ? 1.0 : 0.0;
    s(kTurning) = v0_(0) != 0.0 ? 1.0 : 0.0;
    const Vector2 direction = v.norm() > 0.0 ? Vector2(v / v.norm()) : Vector2(1.0, 0.0);
    s(kDirection) = direction(0);
    s(kDirection + 1) = direction(1);
    s(kTurn) = v0_(0) < 0.0 ? -1.0 : 1.0;
  }

  void output(const Context& c) const override {
    const auto x = c.continuous_state<6>();
    c.output<3>(0) = x.head<3>();
    c.output<3>(1) = x.tail<3>();
  }

  void derivatives(const Context& c) const override {
    const auto x = c.continuous_state<6>();
    const Vector3 pose = x.head<3>();
    const Vector3 velocity = x.tail<3>();
    auto xdot = c.derivative<6>();
    xdot.head<3>() = velocity;
    if (!stick_slip_) {
      xdot.tail<3>() = dynamics_.acceleration(pose, velocity, c.input<2>(0), c.input<3>(1));
      return;
    }
    const auto s = c.discrete_state();
    const Vector3 external = dynamics_.external(pose, c.input<2>(0), c.input<3>(1));
    const Vector3 friction = karnopp_.wrench(external, s(kSliding) != 0.0, s(kTurning) != 0.0,
                                             Vector2(s(kDirection), s(kDirection + 1)), s(kTurn));
    xdot.tail<3>() = (external - friction).cwiseQuotient(dynamics_.mass);
  }

  void zero_crossings(const Context& c, double* g) const override {
    const auto x = c.continuous_state();
    const auto s = c.discrete_state();
    const Vector3 external = dynamics_.external(x.head<3>(), c.input(0), c.input(1));
    const bool sliding = s(kSliding) != 0.0, turning = s(kTurning) != 0.0;
    const Vector2 direction(s(kDirection), s(kDirection + 1));
    g[0] = sliding ? -1.0 : external.tail<2>().norm() - karnopp_.static_force;
    g[1] = sliding ? direction.dot(x.tail<2>()) : 1.0;
    g[2] = turning ? -1.0 : std::abs(external(0)) - karnopp_.static_torque;
    g[3] = turning ? s(kTurn) * x(3) : 1.0;
  }

  void handle_event(const Context& c, const int* crossed) const override {
    const auto x = c.continuous_state();
    auto s = c.discrete_state();
    const Vector3 external = dynamics_.external(x.head<3>(), c.input(0), c.input(1));
    const Vector2 planar = external.tail<2>();
    auto state = c.reset_continuous_state();
    if (crossed[0] != 0 || crossed[1] != 0) {
      if (crossed[1] != 0 && planar.norm() <= karnopp_.static_force) {
        s(kSliding) = 0.0;  // stops: stuck, exactly
        state(4) = 0.0;
        state(5) = 0.0;
      } else if (planar.norm() > 0.0) {
        s(kSliding) = 1.0;  // breaks away, or slides on in the direction of the force
        s(kDirection) = planar(0) / planar.norm();
        s(kDirection + 1) = planar(1) / planar.norm();
      }
    }
    if (crossed[2] != 0 || crossed[3] != 0) {
      if (crossed[3] != 0 && std::abs(external(0)) <= karnopp_.static_torque) {
        s(kTurning) = 0.0;
        state(3) = 0.0;
      } else {
        s(kTurning) = 1.0;
        s(kTurn) = external(0) < 0.0 ? -1.0 : 1.0;
      }
    }
  }

  /// Sliding, the direction of the stop function follows the velocity at each tick (and a
  /// mode left stale by the start or by another block's event is corrected).
  void settle(const Context& c) const override {
    if (!stick_slip_) return;
    const auto x = c.continuous_state();
    auto s = c.discrete_state();
    const Vector2 v = x.tail<2>();
    if (s(kSliding) != 0.0 && v.norm() > 0.0) {
      s(kDirection) = v(0) / v.norm();
      s(kDirection + 1) = v(1) / v.norm();
    }
    if (s(kTurning) != 0.0 && x(3) != 0.0) s(kTurn) = x(3) < 0.0 ? -1.0 : 1.0;
    const Vector3 external = dynamics_.external(x.head<3>(), c.input(0), c.input(1));
    if (s(kSliding) == 0.0 && external.tail<2>().norm() > karnopp_.static_force) {
      const Vector2 planar = external.tail<2>();
      s(kSliding) = 1.0;
      s(kDirection) = planar(0) / planar.norm();
      s(kDirection + 1) = planar(1) / planar.norm();
    }
    if (s(kTurning) == 0.0 && std::abs(external(0)) > karnopp_.static_torque) {
      s(kTurning) = 1.0;
      s(kTurn) = external(0) < 0.0 ? -1.0 : 1.0;
    }
  }

 private:
  /// The karnopp modes in the discrete state: sliding (0/1), the unit direction of sliding (2),
  /// turning (0/1), the sense of turning (+1/-1).
  static constexpr int kSliding = 0, kDirection = 1, kTurning = 3, kTurn = 4, kStates = 5;

  TableDynamics dynamics_;
  Vector3 x0_, v0_;
  bool stick_slip_ = false;
  TableStickSlip karnopp_;
};

TANDEM_REGISTER_BLOCK(Table)

}  // namespace tandem::phri
