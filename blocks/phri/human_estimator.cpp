/// human_estimator: the human's applied force from the table's motion and the robot's measured
/// wrench (eq. 20), u_1,est = G_1^+ (u_c - G_2 u_2,m) with u_c from eq. 1.

#include "control_parameters.hpp"
#include "human_force_estimator.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Estimates the human's applied force (eq. 20). The external wrench on the table follows from
/// the inverse dynamics of eq. 1 on the measured motion, u_c = M_c x_c'' + f_c(x_c'); the
/// robot's share is its measured wrench seen through its rigid grasp, G_2 u_2,m (G_2 the full
/// 3 x 3 grasp matrix, since the wrist sensor also measures the torque the grasp transmits);
/// what is left is the human's, u_c,1 = G_1 u_1. The human applies only a planar force
/// (B_1 = [0 1 0; 0 0 1]), so G_1 is 3 x 2 and eq. 20's inverse is the least-squares
/// pseudo-inverse G_1^+ = (G_1^T G_1)^-1 G_1^T: of the three components of u_c,1, the two
/// forces give the estimate and the torque residual (model error, or a torque the human cannot
/// apply) is distributed in the least-squares sense.
///
/// All inputs feed through. Discrete at the base rate.
class HumanEstimator final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("human_estimator")
        .summary("eq. 20: u_1,est = G_1^+ (M_c x_c'' + f_c(x_c') - G_2 u_2,m)");
    d.input("pose", 3, "measured table pose x_c (rad, m, m)");
    d.input("velocity", 3, "measured table velocity x_c' (rad/s, m/s, m/s)");
    d.input("acceleration", 3, "measured table acceleration x_c'' (rad/s^2, m/s^2, m/s^2)");
    d.input("robot", 3,
            "measured robot wrench u_2,m on the table at its grasp (N m, N, N), inertial");
    d.output("human", 2, "estimated human force u_1,est (N), inertial");
    d.output("human_y", 1, "its component along y^C, (R^T u_1,est)_y (N)").unit("N");
    declare_table(d);
    declare_grasp_human(d);
    declare_grasp_robot(d);
  }

  explicit HumanEstimator(const Parameters& p)
      : estimator_{read_table_mass(p), read_table_friction(p), read_grasp_human(p),
                   read_grasp_robot(p)} {
    p.configure(*this);
    set_sample_time(SampleTime::discrete());
  }

  void output(const Context& c) const override {
    const HumanForceEstimate e =
        estimator_.estimate(c.input(0), c.input(1), c.input(2), c.input(3));
    c.output(0) = e.force;
    c.output(1)(0) = e.along_y;
  }

 private:
  HumanForceEstimator estimator_;
};

TANDEM_REGISTER_BLOCK(HumanEstimator)

}  // namespace tandem::phri
