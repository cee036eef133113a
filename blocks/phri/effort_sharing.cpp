/// effort_sharing: the dyad's sharing strategy and policy, u~ = G+ u^_c + lambda Ker(G) with
/// lambda = -alpha [0 1 0 0] u~_bal^C (paper eq. 9, 11, 12, 15, 17).

#include <cmath>
#include <string>

#include "../parameter_helpers.hpp"
#include "effort_sharing_strategy.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

namespace {

/// A grasp parameter r_ic: 2 finite numbers (m), or `fallback` if absent.
Vector2 read_grasp(const Parameters& p, const std::string& name, const Vector2& fallback) {
  if (!p.has(name)) return fallback;
  const Eigen::VectorXd v = p.vector(name);
  if (v.size() != 2) p.fail(name, "expected 2 numbers (m), got " + std::to_string(v.size()));
  if (!v.allFinite()) p.fail(name, "must be finite");
  return v;
}

}  // namespace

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
/// role allocation compares the estimated human force with (DESIGN, "Expected direction").
///
/// Eq. 12 is the null space of G only if both grasp points lie on one line parallel to y^C
/// (r_1c,x = r_2c,x, r_1c,y != r_2c,y); other grasps are rejected when the block is built.
///
/// Ports: inputs `wrench` (3: u^_c, N m, N, N, frame I), `pose` (3: phi rad, x m, y m of the
/// object; only phi is used), `alpha` (1: policy parameter); outputs `robot` (2: u~_2, N,
/// frame I), `human` (2: u~_1, the force expected of the human, N, frame I), `expected` (1: the
/// human's balanced share along y^C, N). All inputs feed through; inherited sample time.
/// Parameters: `grasp_human` (2, m, default [0, 0.9]: r_1c, from the human's grasp point to the
/// object's origin, frame C), `grasp_robot` (2, m, default [0, -0.9]: r_2c).
class EffortSharing final : public Block {
 public:
  explicit EffortSharing(const Parameters& p)
      : r1c_(read_grasp(p, "grasp_human", {0.0, 0.9})),
        r2c_(read_grasp(p, "grasp_robot", {0.0, -0.9})) {
    if (!dyad_grasps_valid(r1c_, r2c_))
      p.fail(p.has("grasp_robot") ? "grasp_robot" : "grasp_human",
             "the grasp points must differ and lie on one line parallel to y^C (equal x "
             "components, different y components), which eq. 12 assumes");
    declare_input("wrench", 3);
    declare_input("pose", 3);
    declare_input("alpha", 1);
    declare_output("robot", 2);
    declare_output("human", 2);
    declare_output("expected", 1);
  }

  static BlockInfo info() {
    return {
        "effort_sharing",
        "dyad effort sharing u~ = G+ u_c + lambda Ker(G), lambda = -alpha u~_bal,1y^C (eq. 9-17)",
        {{"wrench", "3", "desired external wrench u^_c (N m, N, N), inertial frame"},
         {"pose", "3", "object pose (phi rad, x m, y m); only phi is used"},
         {"alpha", "1", "policy parameter: -1 min robot effort, 0 balanced, 1 max"}},
        {{"robot", "2", "robot's applied force u~_2 (N), inertial frame"},
         {"human", "2", "human's expected applied force u~_1 (N), inertial frame"},
         {"expected", "1",
          "human's balanced share along y^C (N); its sign is eq. 19's expected direction"}},
        {{"grasp_human", "vector", "[0, 0.9]",
          "r_1c: from the human's grasp point to the object's origin, object frame, m"},
         {"grasp_robot", "vector", "[0, -0.9]",
          "r_2c: from the robot's grasp point to the object's origin, object frame, m"}}};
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
