/// admittance: the robot's admittance-type force control (eq. 21),
/// M_r x_2'' + D_r x_2' = u_2 - u_2,m, integrated to the commanded grasp pose.

#include "admittance_control.hpp"
#include "control_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Renders the admittance of eq. 21 in the full grasp pose x_2 = (phi, x, y), inertial frame:
///   M_r x_2'' + D_r x_2' = u_2 - u_2,m,   u_2 = (0, command),
/// with M_r, D_r diagonal. The commanded torque is zero (the paper zeroes the ineffective
/// components of u_2, so that u_2 is the applied wrench u_2~ of a planar force); the heading
/// still moves under the measured torque, so a rigid grasp can turn with the table.
/// Integrated with semi-implicit (symplectic) Euler at the block's period h:
///   v[k+1] = v[k] + h M_r^-1 (u_2[k] - u_2,m[k] - D_r v[k]),   x[k+1] = x[k] + h v[k+1],
/// stable for h < 2 min(M_r / D_r) (0.08 s with the paper's numbers). The outputs are the
/// state, so the inputs are not direct feed-through and the block breaks the loop through the
/// arm servo and the wrist sensor. The initial velocity is zero. Discrete at the base rate.
class Admittance final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("admittance")
        .summary("eq. 21: M_r x_2'' + D_r x_2' = (0, command) - measured, semi-implicit Euler");
    d.input("command", 2, "commanded robot force u_2 from effort sharing (N), inertial")
        .no_feedthrough();
    d.input("measured", 3, "measured robot wrench u_2,m on the table (N m, N, N), inertial")
        .no_feedthrough();
    d.output("pose", 3, "commanded grasp pose x_2 (rad, m, m)").unit("rad, m, m");
    d.output("velocity", 3, "commanded grasp velocity x_2' (rad/s, m/s, m/s)")
        .unit("rad/s, m/s, m/s");
    declare_robot_admittance(d);
    d.vector("x0").unit("rad, m, m").size(3).doc("initial grasp pose");
  }

  explicit Admittance(const Parameters& p)
      : control_{read_robot_mass(p), read_robot_damping(p)}, x0_(fixed_vector<3>(p, "x0")) {
    p.configure(*this);
    declare_discrete_state(6);
    set_sample_time(SampleTime::discrete());
  }

  void initialize(const Context& c) const override {
    auto state = c.discrete_state();
    state.head<3>() = x0_;
    state.tail<3>().setZero();
  }

  void output(const Context& c) const override {
    const auto state = c.discrete_state();
    c.output(0) = state.head<3>();
    c.output(1) = state.tail<3>();
  }

  void update(const Context& c) const override {
    auto state = c.discrete_state();
    Vector3 pose = state.head<3>(), velocity = state.tail<3>();
    control_.step(c.period(), c.input(0), c.input(1), pose, velocity);
    state.head<3>() = pose;
    state.tail<3>() = velocity;
  }

 private:
  AdmittanceControl control_;
  Vector3 x0_;  ///< initial grasp pose
};

TANDEM_REGISTER_BLOCK(Admittance)

}  // namespace tandem::phri
