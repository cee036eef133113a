/// base_follower: the mobile base's three P-controllers of eq. 22 (paper section 4.2, Fig. 10).

#include <vector>

#include "base_follower_law.hpp"
#include "phri_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Keeps the arm inside its workspace by moving the base toward a desired relative
/// configuration of gripper and base: x_b'^R = diag(K_hdg, K_dst, K_tng) (e_hdg, e_dst, e_tng)
/// (eq. 22). With the gripper measured at x_m^R in the robot frame R and desired at
/// x_d^R = (reach_x, reach_y), e_dst and e_tng are the components of x_m^R - x_d^R along and
/// across the base's x axis, and e_hdg is the gripper's heading relative to the base minus
/// `heading`.
/// The commanded speed and turn rate are limited (the speed by scaling the planar velocity, so
/// that its direction is kept). Discrete at the base rate.
class BaseFollower final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("base_follower")
        .summary("base velocity from heading, distance and tangential errors (eq. 22)");
    d.input("base_pose", 3, "base pose (rad, m, m), inertial");
    d.input("gripper_pose", 3, "gripper pose (rad, m, m), inertial");
    d.output("command", 3, "base velocity in the robot frame R (rad/s, m/s, m/s)")
        .unit("rad/s, m/s, m/s");
    d.vector("gains")
        .default_value(std::vector<double>{2.0, 2.0, 2.0})
        .unit("1/s")
        .size(3)
        .positive()
        .doc("K_hdg, K_dst, K_tng");
    d.vector("reach")
        .default_value(std::vector<double>{0.6, 0.0})
        .unit("m")
        .size(2)
        .doc("desired gripper position x_d^R in R");
    d.parameter("heading", &BaseFollower::heading_)
        .default_value(0.0)
        .unit("rad")
        .doc("desired gripper heading in R");
    d.parameter("max_speed", &BaseFollower::max_speed_)
        .default_value(1.5)
        .unit("m/s")
        .positive()
        .doc("limit of the commanded speed");
    d.parameter("max_rate", &BaseFollower::max_rate_)
        .default_value(1.5)
        .unit("rad/s")
        .positive()
        .doc("limit of the commanded turn rate");
  }

  explicit BaseFollower(const Parameters& p)
      : gains_(fixed_vector<3>(p, "gains")), reach_(fixed_vector<2>(p, "reach")) {
    p.configure(*this);
    law_ = {gains_, reach_, heading_, max_speed_, max_rate_};
    set_sample_time(SampleTime::discrete());
  }

  void output(const Context& c) const override {
    c.output(0) = law_.command(c.input(0), c.input(1));
  }

 private:
  Vector3 gains_;
  Vector2 reach_;
  double heading_, max_speed_, max_rate_;  ///< bound to the parameters, copied into law_
  BaseFollowerLaw law_{};
};

TANDEM_REGISTER_BLOCK(BaseFollower)

}  // namespace tandem::phri
