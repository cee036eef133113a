// Tests of the effort sharing strategy and policy (paper eq. 9, 11, 12, 15, 17): the general
// N-agent grasp math of blocks/phri/effort_sharing_strategy.hpp against the paper's formulas,
// and the effort_sharing block inside a diagram.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "harness.hpp"
#include "phri/effort_sharing_strategy.hpp"

namespace {

using tandem::phri::DyadShares;
using tandem::phri::Matrix34;
using tandem::phri::Matrix43;
using tandem::phri::Vector2;
using tandem::phri::Vector3;
using tandem::phri::Vector4;
using tandem::testing::compile_error;
using tandem::testing::simulate;

const Vector2 kHuman{0.0, 0.9};   // r_1c, m (the block's default)
const Vector2 kRobot{0.0, -0.9};  // r_2c, m
const std::vector<double> kAngles = {0.0, 0.3, -1.2, 2.5, 3.0};

// The y^C components (human, robot) of stacked applied forces u~ (frame I) at heading phi.
Eigen::Vector2d y_components(const Vector4& u, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  // y^C of a force f in I is R^T f's second element: -sin(phi) f_x + cos(phi) f_y.
  return {-s * u(0) + c * u(1), -s * u(2) + c * u(3)};
}

// A wrench (0, F R e_y): a pure force F along y^C at heading phi.
Vector3 force_along_y(double phi, double force) {
  return {0.0, -std::sin(phi) * force, std::cos(phi) * force};
}

// ---------------------------------------------------------------------------------------------
// grasp matrix, pseudo-inverse, null space

TEST(PhriSharingGrasp, TransposeIsEquation11) {
  const Vector2 r1{0.2, 0.85}, r2{-0.1, -0.95};
  for (double phi : kAngles) {
    const double s = std::sin(phi), c = std::cos(phi);
    Eigen::Matrix<double, 4, 3> expected;       // eq. 11, typed from the paper
    expected << s * r1.x() + c * r1.y(), 1, 0,  //
        -c * r1.x() + s * r1.y(), 0, 1,         //
        s * r2.x() + c * r2.y(), 1, 0,          //
        -c * r2.x() + s * r2.y(), 0, 1;
    const Matrix34 g = tandem::phri::dyad_grasp_matrix(phi, r1, r2);
    EXPECT_TRUE(g.transpose().isApprox(expected, 1e-14)) << "phi = " << phi << "\n" << g;
    const std::vector<Vector2> grasps = {r1, r2};
    const Eigen::MatrixXd general = tandem::phri::grasp_matrix(phi, grasps);
    ASSERT_EQ(general.rows(), 3);
    ASSERT_EQ(general.cols(), 4);
    EXPECT_TRUE(general.isApprox(g, 1e-14));
  }
}

TEST(PhriSharingGrasp, PseudoInverseIsARightInverse) {
  for (double phi : kAngles) {
    const Matrix34 g = tandem::phri::dyad_grasp_matrix(phi, kHuman, kRobot);
    const Matrix43 fast = tandem::phri::dyad_pseudo_inverse(g);
    EXPECT_TRUE((g * fast).isApprox(Eigen::Matrix3d::Identity(), 1e-12)) << "phi = " << phi;
    const Eigen::MatrixXd general = tandem::phri::pseudo_inverse(g);
    EXPECT_TRUE(general.isApprox(fast, 1e-12)) << "phi = " << phi;
    // The Penrose conditions that make it the Moore-Penrose inverse.
    EXPECT_TRUE((fast * g * fast).isApprox(fast, 1e-12));
    const Eigen::Matrix4d projector = fast * g;
    EXPECT_TRUE(projector.isApprox(projector.transpose(), 1e-12));
  }
}

TEST(PhriSharingGrasp, ThreeAgentsHaveAThreeDimensionalNullSpace) {
  const std::vector<Vector2> grasps = {{0.0, 0.9}, {0.0, -0.9}, {0.5, 0.0}};
  const Eigen::MatrixXd g = tandem::phri::grasp_matrix(0.7, grasps);
  ASSERT_EQ(g.cols(), 6);
  EXPECT_TRUE((g * tandem::phri::pseudo_inverse(g)).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  const Eigen::MatrixXd kernel = tandem::phri::null_space_basis(g);
  ASSERT_EQ(kernel.cols(), 3);
  EXPECT_LT((g * kernel).norm(), 1e-12);
  EXPECT_TRUE((kernel.transpose() * kernel).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(PhriSharingGrasp, PseudoInverseOfARankDeficientMatrix) {
  // Both agents at the same point: rank 2, G+ still satisfies G G+ G = G.
  const std::vector<Vector2> grasps = {{0.0, 0.9}, {0.0, 0.9}};
  const Eigen::MatrixXd g = tandem::phri::grasp_matrix(0.4, grasps);
  const Eigen::MatrixXd pinv = tandem::phri::pseudo_inverse(g);
  EXPECT_TRUE((g * pinv * g).isApprox(g, 1e-12));
  EXPECT_EQ(tandem::phri::null_space_basis(g).cols(), 2);
  EXPECT_FALSE(tandem::phri::dyad_grasps_valid(grasps[0], grasps[1]));
}

TEST(PhriSharingGrasp, NullSpaceIsEquation12) {
  for (double phi : kAngles) {
    const Matrix34 g = tandem::phri::dyad_grasp_matrix(phi, kHuman, kRobot);
    const Eigen::MatrixXd kernel = tandem::phri::null_space_basis(g);
    ASSERT_EQ(kernel.cols(), 1) << "phi = " << phi;
    // diag(R, R) [0 1 0 -1]^T, typed from eq. 12.
    const double s = std::sin(phi), c = std::cos(phi);
    const Vector4 eq12{-s, c, s, -c};
    EXPECT_TRUE(tandem::phri::dyad_null_space(phi).isApprox(eq12, 1e-15));
    EXPECT_LT((g * eq12).norm(), 1e-14);
    // Parallel: |cos angle| = 1.
    const double cosine = kernel.col(0).dot(eq12) / (kernel.col(0).norm() * eq12.norm());
    EXPECT_NEAR(std::abs(cosine), 1.0, 1e-12) << "phi = " << phi;
  }
}

TEST(PhriSharingGrasp, Equation12NeedsGraspsOnALineAlongYc) {
  EXPECT_TRUE(tandem::phri::dyad_grasps_valid({0.0, 0.9}, {0.0, -0.9}));
  EXPECT_TRUE(tandem::phri::dyad_grasps_valid({0.3, 0.9}, {0.3, -0.5}));
  EXPECT_FALSE(tandem::phri::dyad_grasps_valid({0.1, 0.9}, {0.0, -0.9}));
  // Off the line, eq. 12 is not in the kernel: the pair of opposite forces makes a torque.
  const Matrix34 g = tandem::phri::dyad_grasp_matrix(0.0, {0.1, 0.9}, {0.0, -0.9});
  EXPECT_GT((g * tandem::phri::dyad_null_space(0.0)).norm(), 0.05);
}

// ---------------------------------------------------------------------------------------------
// sharing policy (eq. 17)

TEST(PhriSharingPolicy, PureYcForceIsSharedByAlpha) {
  const double force = 30.0;  // N along y^C
  struct Case {
    double alpha, human, robot;  // shares of the force
  };
  for (const Case& k : {Case{-1.0, 1.0, 0.0}, Case{0.0, 0.5, 0.5}, Case{1.0, 0.0, 1.0}}) {
    for (double phi : kAngles) {
      const DyadShares shares =
          tandem::phri::share_effort(force_along_y(phi, force), phi, k.alpha, kHuman, kRobot);
      const Eigen::Vector2d y = y_components(shares.applied, phi);
      EXPECT_NEAR(y(0), k.human * force, 1e-10) << "alpha " << k.alpha << " phi " << phi;
      EXPECT_NEAR(y(1), k.robot * force, 1e-10) << "alpha " << k.alpha << " phi " << phi;
      // Nothing along x^C: no x^C force is needed.
      EXPECT_NEAR(shares.balanced_object(0), 0.0, 1e-10);
      EXPECT_NEAR(shares.balanced_object(2), 0.0, 1e-10);
      EXPECT_NEAR(shares.expected_human_y(), 0.5 * force, 1e-10);
    }
  }
}

TEST(PhriSharingPolicy, EfficientForAlphaInRangeCounteractingOutside) {
  const std::vector<Vector3> wrenches = {
      {0.0, 0.0, 40.0}, {5.0, 10.0, -20.0}, {-12.0, 30.0, 8.0}, {3.0, -25.0, -25.0}};
  const std::vector<std::pair<Vector2, Vector2>> grasps = {
      {kHuman, kRobot}, {{0.0, 0.6}, {0.0, -1.1}}, {{0.2, 0.9}, {0.2, -0.9}}};
  for (const auto& [r1, r2] : grasps) {
    for (double phi : kAngles) {
      const Matrix34 g = tandem::phri::dyad_grasp_matrix(phi, r1, r2);
      for (const Vector3& wrench : wrenches) {
        for (double alpha : {-1.0, -0.6, -0.2, 0.0, 0.25, 0.8, 1.0, -1.5, 1.3, 3.0}) {
          const DyadShares shares = tandem::phri::share_effort(wrench, phi, alpha, r1, r2);
          // G u~ = u^_c exactly: no internal wrench leaks into the external one.
          EXPECT_LT((g * shares.applied - wrench).norm(), 1e-10 * (1.0 + wrench.norm()));
          const Eigen::Vector2d y = y_components(shares.applied, phi);
          // The y^C shares: (1 - alpha) b and (1 + alpha) b, b the balanced share.
          const double b = shares.expected_human_y();
          EXPECT_NEAR(y(0), (1.0 - alpha) * b, 1e-10);
          EXPECT_NEAR(y(1), (1.0 + alpha) * b, 1e-10);
          if (std::abs(b) < 1e-9) continue;
          if (std::abs(alpha) <= 1.0) {
            // (At |alpha| = 1 one share is 0 up to rounding.)
            EXPECT_GE(y(0) * y(1), -1e-9) << "alpha " << alpha << ": counteracting y^C forces";
          } else {
            EXPECT_LT(y(0) * y(1), 0.0) << "alpha " << alpha << ": expected counteracting";
          }
        }
      }
    }
  }
}

TEST(PhriSharingPolicy, ExpectedIsTheBalancedShareWhateverAlpha) {
  const double phi = 0.4;
  const Vector3 forward = force_along_y(phi, 20.0), back = force_along_y(phi, -20.0);
  for (double alpha : {-1.0, 0.0, 1.0}) {
    EXPECT_NEAR(tandem::phri::share_effort(forward, phi, alpha, kHuman, kRobot).expected_human_y(),
                10.0, 1e-10);
    EXPECT_NEAR(tandem::phri::share_effort(back, phi, alpha, kHuman, kRobot).expected_human_y(),
                -10.0, 1e-10);
  }
}

// ---------------------------------------------------------------------------------------------
// the block

std::string sharing_diagram(const std::string& wrench, const std::string& pose,
                            const std::string& alpha, const std::string& extra = "") {
  return "name: t\nrate: 1000\nduration: 1\nblocks:\n"
         "  w: {type: constant, value: " +
         wrench +
         "}\n"
         "  p: {type: constant, value: " +
         pose +
         "}\n"
         "  a: {type: constant, value: " +
         alpha +
         "}\n"
         "  s: {type: effort_sharing" +
         extra +
         "}\n"
         "wires:\n  - w.y -> s.wrench\n  - p.y -> s.pose\n  - a.y -> s.alpha\n";
}

TEST(PhriSharingBlock, OutputsTheSharesOfTheStrategy) {
  const double phi = 0.6;
  const Vector3 wrench{4.0, -15.0, 22.0};
  for (double alpha : {-1.0, 0.3, 1.0}) {
    auto sim = simulate(sharing_diagram("[4, -15, 22]", "[0.6, 1.5, -2]", std::to_string(alpha)));
    const DyadShares shares = tandem::phri::share_effort(wrench, phi, alpha, kHuman, kRobot);
    ASSERT_EQ(sim->signal("s.robot").size(), 2);
    ASSERT_EQ(sim->signal("s.human").size(), 2);
    ASSERT_EQ(sim->signal("s.expected").size(), 1);
    EXPECT_NEAR(sim->signal("s.human")(0), shares.applied(0), 1e-12);
    EXPECT_NEAR(sim->signal("s.human")(1), shares.applied(1), 1e-12);
    EXPECT_NEAR(sim->signal("s.robot")(0), shares.applied(2), 1e-12);
    EXPECT_NEAR(sim->signal("s.robot")(1), shares.applied(3), 1e-12);
    EXPECT_NEAR(sim->signal("s.expected")(0), shares.expected_human_y(), 1e-12);
    // Human and robot forces compose the wrench (eq. 3).
    Vector4 stacked;
    stacked << sim->signal("s.human"), sim->signal("s.robot");
    const Matrix34 g = tandem::phri::dyad_grasp_matrix(phi, kHuman, kRobot);
    EXPECT_LT((g * stacked - wrench).norm(), 1e-10);
  }
}

TEST(PhriSharingBlock, MinimumRobotEffortLeavesTheYcForceToTheHuman) {
  // phi = 0: y^C is y. 30 N along y: at alpha = -1 the human does it all.
  auto sim = simulate(sharing_diagram("[0, 0, 30]", "[0, 0, 0]", "-1"));
  EXPECT_NEAR(sim->signal("s.human")(1), 30.0, 1e-10);
  EXPECT_NEAR(sim->signal("s.robot")(1), 0.0, 1e-10);
  EXPECT_NEAR(sim->signal("s.expected")(0), 15.0, 1e-10);
}

TEST(PhriSharingBlock, ExpectedSignFollowsTheSharableForce) {
  // phi = pi/2: y^C is -x. A push along -x is positive along y^C.
  auto forward = simulate(sharing_diagram("[0, -20, 0]", "[1.5707963267948966, 0, 0]", "1"));
  EXPECT_NEAR(forward->signal("s.expected")(0), 10.0, 1e-10);
  auto back = simulate(sharing_diagram("[0, 20, 0]", "[1.5707963267948966, 0, 0]", "1"));
  EXPECT_NEAR(back->signal("s.expected")(0), -10.0, 1e-10);
  // At alpha = 1 the human's share vanishes but the expected direction does not.
  EXPECT_NEAR(back->signal("s.human").norm(), 0.0, 1e-10);
}

TEST(PhriSharingBlock, FollowsItsInputsEveryStep) {
  // Inputs driven by a time-varying source: feed-through, inherited rate.
  const std::string yaml =
      "name: t\nrate: 1000\nduration: 1\nblocks:\n"
      "  w: {type: constant, value: [0, 0, 10]}\n"
      "  p: {type: constant, value: [0, 0, 0]}\n"
      "  a: {type: ramp, slope: 1, initial: -1}\n"
      "  s: {type: effort_sharing}\n"
      "wires:\n  - w.y -> s.wrench\n  - p.y -> s.pose\n  - a.y -> s.alpha\n";
  auto sim = simulate(yaml);
  sim->advance_to(0.5);  // alpha = -0.5: human 7.5 N, robot 2.5 N
  EXPECT_NEAR(sim->signal("s.human")(1), 7.5, 1e-9);
  EXPECT_NEAR(sim->signal("s.robot")(1), 2.5, 1e-9);
}

TEST(PhriSharingBlock, RejectsGraspsOffTheYcLine) {
  const std::string error = compile_error(sharing_diagram(
      "[0, 0, 1]", "[0, 0, 0]", "0", ", grasp_human: [0.1, 0.9], grasp_robot: [0, -0.9]"));
  EXPECT_NE(error.find("test.yaml:8:"), std::string::npos) << error;
  EXPECT_NE(error.find("grasp_robot"), std::string::npos) << error;
}

TEST(PhriSharingBlock, RejectsAGraspOfTheWrongSize) {
  const std::string error =
      compile_error(sharing_diagram("[0, 0, 1]", "[0, 0, 0]", "0", ", grasp_human: [0, 0.9, 1]"));
  EXPECT_NE(error.find("test.yaml:8:"), std::string::npos) << error;
  EXPECT_NE(error.find("grasp_human"), std::string::npos) << error;
}

}  // namespace
