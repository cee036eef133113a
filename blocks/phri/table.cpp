/// table: the carried object, planar rigid body of eq. 1 with Coulomb friction at its feet.

#include <vector>

#include "control_parameters.hpp"
#include "table_dynamics.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Plant of eq. 1: M_c x_c'' + f_c(x_c') = u_c with u_c = G_1 u_1 + G_2 u_2 (eq. 3): the
/// human's planar force at grasp 1 and the full wrench the robot's wrist applies at grasp 2.
/// Friction is the regularised Coulomb law of table_friction.hpp (no events: see there why).
/// The inputs act only through the state (no direct feed-through). Continuous.
class Table final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("table").summary("carried table: M_c x'' + f_c(x') = G_1 u_1 + G_2 u_2 (eq. 1, 3)");
    d.input("human", 2, "human's force at its grasp (N), inertial").no_feedthrough();
    d.input("robot", 3, "robot's wrench at its grasp (N m, N, N), inertial").no_feedthrough();
    d.output("pose", 3, "(phi rad, x m, y m)");
    d.output("velocity", 3, "(phi' rad/s, x' m/s, y' m/s)");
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
  }

  explicit Table(const Parameters& p)
      : dynamics_{read_table_mass(p), read_grasp_human(p), read_grasp_robot(p),
                  read_table_friction(p)},
        x0_(fixed_vector<3>(p, "x0")),
        v0_(fixed_vector<3>(p, "v0")) {
    p.configure(*this);
    declare_continuous_state(6);
    set_sample_time(SampleTime::continuous());
  }

  void initialize(const Context& c) const override {
    auto x = c.initial_continuous_state();
    x.head<3>() = x0_;
    x.tail<3>() = v0_;
  }

  void output(const Context& c) const override {
    const auto x = c.continuous_state();
    c.output(0) = x.head<3>();
    c.output(1) = x.tail<3>();
  }

  void derivatives(const Context& c) const override {
    const auto x = c.continuous_state();
    const Vector3 pose = x.head<3>();
    const Vector3 velocity = x.tail<3>();
    auto xdot = c.derivative();
    xdot.head<3>() = velocity;
    xdot.tail<3>() = dynamics_.acceleration(pose, velocity, c.input(0), c.input(1));
  }

 private:
  TableDynamics dynamics_;
  Vector3 x0_, v0_;
};

TANDEM_REGISTER_BLOCK(Table)

}  // namespace tandem::phri
