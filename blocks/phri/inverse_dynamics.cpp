/// inverse_dynamics: the feedforward wrench of eq. 24, u_c,dyn = M x_c,d'' + f, for the table
/// (eq. 1) together with the robot's rendered admittance (eq. 21) seen through a rigid grasp.

#include "control_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// The inverse dynamics of the combined robot-table system (eq. 24, DESIGN "Coupling").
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
      : mass_(read_table_mass(p)),
        friction_(read_table_friction(p)),
        grasp_robot_(read_grasp_robot(p)),
        robot_mass_(read_robot_mass(p)),
        robot_damping_(read_robot_damping(p)) {
    p.configure(*this);
    set_sample_time(SampleTime::discrete());
  }

  void output(const Context& c) const override {
    const Vector3 pose = c.input(0);
    const Vector3 velocity = c.input(1);
    const Vector3 acceleration = c.input(2);
    const Matrix3 g = full_grasp_matrix(pose(0), grasp_robot_);
    const Vector3 bias = grasp_acceleration_bias(pose, velocity, grasp_robot_);
    const Vector3 grasp_velocity = g.transpose() * velocity;
    const Vector3 grasp_acceleration = g.transpose() * acceleration + bias;
    // M x'' + f = M_c x'' + f_c + G_2 (M_r (G_2^T x'' + b) + D_r G_2^T x').
    const Vector3 robot =
        robot_mass_.cwiseProduct(grasp_acceleration) + robot_damping_.cwiseProduct(grasp_velocity);
    c.output(0) = mass_.cwiseProduct(acceleration) + friction_.wrench(velocity) + g * robot;
  }

 private:
  Vector3 mass_;  ///< diagonal of M_c
  TableFriction friction_;
  Vector2 grasp_robot_;    ///< r_2c, m
  Vector3 robot_mass_;     ///< diagonal of M_r
  Vector3 robot_damping_;  ///< diagonal of D_r
};

TANDEM_REGISTER_BLOCK(InverseDynamics)

}  // namespace tandem::phri
