/// inverse_dynamics: the feedforward wrench of eq. 24, u_c,dyn = M x_c,d'' + f, for the table
/// (eq. 1) together with the robot's rendered admittance (eq. 21) seen through a rigid grasp.

#include "control_parameters.hpp"
#include "coupled_inverse_dynamics.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// The inverse dynamics of the combined robot-table system (eq. 24, docs/design.md, "Coupling").
///
/// With a rigid grasp the robot's grasp pose follows the table, x_2' = G_2^T x_c' and
/// x_2'' = G_2^T x_c'' + b (eq. 4-5), and the admittance of eq. 21 makes the robot push on the
/// table with u_2 - M_r x_2'' - D_r x_2'. Adding that to eq. 1 gives
///   M = M_c + G_2 M_r G_2^T,
///   f = f_c(x_c,d') + G_2 (D_r G_2^T x_c,d' + M_r b),
///   u_c,dyn = M x_c,d'' + f,
/// the wrench the agents' commands must sum to for the table to follow x_c,d. G_2 is the full
/// (3 x 3) grasp matrix at the measured heading, b = phi'^2 R r_2c the velocity-product part of
/// the grasp acceleration, evaluated, like f, at the desired velocity (eq. 24's M(x_c, x_c,d'),
/// f(x_c, x_c,d')). f_c is the regularised Coulomb friction of TableFriction.
///
/// All inputs feed through. Discrete at the base rate.
class InverseDynamics final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("inverse_dynamics")
        .summary("eq. 24: u_c,dyn = M x_c,d'' + f, table (eq. 1) plus rendered robot (eq. 21)");
    d.input("pose", 3, "measured table pose x_c (phi rad, x m, y m)");
    d.input("velocity", 3, "desired table velocity x_c,d' (rad/s, m/s, m/s)");
    d.input("acceleration", 3, "desired table acceleration x_c,d'' (rad/s^2, m/s^2, m/s^2)");
    d.output("wrench", 3, "feedforward wrench u_c,dyn (N m, N, N), inertial");
    declare_table(d);
    declare_grasp_robot(d);
    declare_robot_admittance(d);
  }

  explicit InverseDynamics(const Parameters& p)
      : dynamics_{read_table_mass(p), read_table_friction(p), read_grasp_robot(p),
                  read_robot_mass(p), read_robot_damping(p)} {
    p.configure(*this);
    set_sample_time(SampleTime::discrete());
  }

  void output(const Context& c) const override {
    c.output(0) = dynamics_.wrench(c.input(0), c.input(1), c.input(2));
  }

 private:
  CoupledInverseDynamics dynamics_;
};

TANDEM_REGISTER_BLOCK(InverseDynamics)

}  // namespace tandem::phri
