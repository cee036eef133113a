/// table: the carried object, planar rigid body of eq. 1 with Coulomb friction at its feet.

#include "control_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Plant of eq. 1: M_c x_c'' + f_c(x_c') = u_c with u_c = G_1 u_1 + G_2 u_2 (eq. 3): the
/// human's planar force at grasp 1 and the full wrench the robot's wrist applies at grasp 2.
/// Friction is the regularised Coulomb law of table_friction.hpp (no events: see there why).
/// Ports: inputs `human` (2: force at the human's grasp, inertial, N), `robot` (3: wrench at
/// the robot's grasp, inertial, N m and N); outputs `pose` (3: phi rad, x m, y m),
/// `velocity` (3: rad/s, m/s).
/// Parameters: `mass` (3: inertia kg m^2, mass kg, mass kg), `friction_force` (N),
/// `friction_torque` (N m), `friction_speed` (m/s), `friction_rate` (rad/s), `grasp_human`,
/// `grasp_robot` (2 each: r_ic from grasp to origin, object frame, m), `x0` (3: initial pose),
/// `v0` (3: initial velocity).
class Table final : public Block {
 public:
  explicit Table(const Parameters& p)
      : mass_(read_table_mass(p)),
        grasp_human_(read_grasp_human(p)),
        grasp_robot_(read_grasp_robot(p)),
        friction_(read_table_friction(p)),
        x0_(fixed_vector<3>(p, "x0", Vector3::Zero())),
        v0_(fixed_vector<3>(p, "v0", Vector3::Zero())) {
    declare_input("human", 2, false);
    declare_input("robot", 3, false);
    declare_output("pose", 3);
    declare_output("velocity", 3);
    declare_continuous_state(6);
    set_sample_time(SampleTime::continuous());
  }

  static BlockInfo info() {
    return {"table",
            "carried table: M_c x'' + f_c(x') = G_1 u_1 + G_2 u_2 (eq. 1, 3)",
            {{"human", "2", "human's force at its grasp, inertial, N"},
             {"robot", "3", "robot's wrench at its grasp, inertial"}},
            {{"pose", "3", "(phi, x, y)"}, {"velocity", "3", "(phi', x', y')"}},
            {{"mass", "vector", "[13.5, 44, 44]", "diag M_c: kg m^2, kg, kg"},
             {"friction_force", "number", "14", "Coulomb force at the feet, N"},
             {"friction_torque", "number", "13.3", "Coulomb torque about the centre, N m"},
             {"friction_speed", "number", "0.01", "regularisation speed, m/s"},
             {"friction_rate", "number", "0.01", "regularisation rate, rad/s"},
             {"grasp_human", "vector", "[0, 0.9]", "r_1c, object frame, m"},
             {"grasp_robot", "vector", "[0, -0.9]", "r_2c, object frame, m"},
             {"x0", "vector", "[0, 0, 0]", "initial pose"},
             {"v0", "vector", "[0, 0, 0]", "initial velocity"}}};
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
    const Vector2 human = c.input(0);
    const Vector3 robot = c.input(1);
    const Vector3 external = partial_grasp_matrix(pose(0), grasp_human_) * human +
                             full_grasp_matrix(pose(0), grasp_robot_) * robot;
    auto xdot = c.derivative();
    xdot.head<3>() = velocity;
    xdot.tail<3>() = (external - friction_.wrench(velocity)).cwiseQuotient(mass_);
  }

 private:
  Vector3 mass_;
  Vector2 grasp_human_, grasp_robot_;
  TableFriction friction_;
  Vector3 x0_, v0_;
};

TANDEM_REGISTER_BLOCK(Table)

}  // namespace tandem::phri
