/// effort_sharing: the dyad's sharing strategy and policy, u~ = G+ u^_c + lambda Ker(G) with
/// lambda = -alpha [0 1 0 0] u~_bal^C (paper eq. 9, 11, 12, 15, 17).

#include "effort_sharing_strategy.hpp"
#include "phri_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Splits the desired external wrench between the human (i = 1) and the robot (i = 2).
///
/// u~_bal = G+ u^_c is the minimum-norm decomposition (eq. 9 with lambda = 0, G of eq. 11);
/// u~_bal^C = diag(R, R)^T u~_bal (eq. 15); lambda = -alpha [0 1 0 0] u~_bal^C (eq. 17); and
/// u~ = u~_bal + lambda diag(R, R) [0 1 0 -1]^T (eq. 9, 12). Only the y^C components move with
/// alpha: alpha = -1 gives the robot no share along y^C (minimum robot effort, eq. 16), 0 the
/// balanced split (eq. 13), 1 gives the human none (maximum robot effort, eq. 14). For alpha in
/// [-1, 1] both y^C shares keep the sign of the balanced one (no internal squeeze); G u~ = u^_c
/// for every alpha.
///
/// `expected` is the human's balanced share along y^C, [0 1 0 0] u~_bal^C: not the alpha-scaled
/// share, which vanishes at alpha = 1. Its sign is the expected direction of eq. 19 that the
/// role allocation compares the estimated human force with (docs/design.md, "Expected direction").
///
/// Eq. 12 is the null space of G only if both grasp points lie on one line parallel to y^C
/// (r_1c,x = r_2c,x, r_1c,y != r_2c,y); other grasps are rejected when the block is built.
///
/// All inputs feed through; inherited sample time.
class EffortSharing final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("effort_sharing")
        .summary(
            "dyad effort sharing u~ = G+ u_c + lambda Ker(G), "
            "lambda = -alpha u~_bal,1y^C (eq. 9-17)");
    d.input("wrench", 3, "desired external wrench u^_c (N m, N, N), inertial frame");
    d.input("pose", 3, "object pose (phi rad, x m, y m); only phi is used");
    d.input("alpha", 1, "policy parameter: -1 min robot effort, 0 balanced, 1 max");
    d.output("robot", 2, "robot's applied force u~_2 (N), inertial frame");
    d.output("human", 2, "human's expected applied force u~_1 (N), inertial frame");
    d.output("expected", 1,
             "human's balanced share along y^C (N); its sign is eq. 19's expected direction");
    declare_grasp_human(d);
    declare_grasp_robot(d);
  }

  explicit EffortSharing(const Parameters& p)
      : r1c_(read_grasp_human(p)), r2c_(read_grasp_robot(p)) {
    p.configure(*this);
    if (!dyad_grasps_valid(r1c_, r2c_))
      p.fail(p.has("grasp_robot") ? "grasp_robot" : "grasp_human",
             "the grasp points must differ and lie on one line parallel to y^C (equal x "
             "components, different y components), which eq. 12 assumes");
  }

  void output(const Context& c) const override {
    const Vector3 wrench = c.input(0);
    const double phi = c.input(1)(0);
    const double alpha = c.input(2)(0);
    const DyadShares shares = share_effort(wrench, phi, alpha, r1c_, r2c_);
    c.output(0) = shares.applied.tail<2>();
    c.output(1) = shares.applied.head<2>();
    c.output(2)(0) = shares.expected_human_y();
  }

 private:
  Vector2 r1c_;
  Vector2 r2c_;
};

TANDEM_REGISTER_BLOCK(EffortSharing)

}  // namespace tandem::phri
