/// base_follower: the mobile base's three P-controllers of eq. 22 (paper section 4.2, Fig. 10).

#include <algorithm>

#include "phri_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Keeps the arm inside its workspace by moving the base toward a desired relative
/// configuration of gripper and base: x_b'^R = diag(K_hdg, K_dst, K_tng) (e_hdg, e_dst, e_tng)
/// (eq. 22). With the gripper measured at x_m^R in the robot frame R and desired at
/// x_d^R = (reach_x, reach_y), e_dst and e_tng are the components of x_m^R - x_d^R along and
/// across the base's x axis, and e_hdg is the gripper's heading relative to the base minus
/// `heading`.
/// Ports: inputs `base_pose`, `gripper_pose` (3 each, inertial); output `command` (3: base
/// velocity phi' rad/s, x' m/s, y' m/s in R).
/// Parameters: `gains` (3: K_hdg, K_dst, K_tng, 1/s), `reach` (2: desired gripper position in
/// R, m), `heading` (desired gripper heading in R, rad), `max_speed` (m/s), `max_rate` (rad/s).
class BaseFollower final : public Block {
 public:
  explicit BaseFollower(const Parameters& p)
      : gains_(positive_vector<3>(p, "gains", Vector3(2.0, 2.0, 2.0))),
        reach_(fixed_vector<2>(p, "reach", Vector2(0.6, 0.0))),
        heading_(p.number("heading", 0.0)),
        max_speed_(p.number("max_speed", 1.5)),
        max_rate_(p.number("max_rate", 1.5)) {
    if (max_speed_ <= 0) p.fail("max_speed", "must be positive");
    if (max_rate_ <= 0) p.fail("max_rate", "must be positive");
    declare_input("base_pose", 3);
    declare_input("gripper_pose", 3);
    declare_output("command", 3);
    set_sample_time(SampleTime::discrete());
  }

  static BlockInfo info() {
    return {"base_follower",
            "base velocity from heading, distance and tangential errors (eq. 22)",
            {{"base_pose", "3", "base pose, inertial"},
             {"gripper_pose", "3", "gripper pose, inertial"}},
            {{"command", "3", "base velocity in the robot frame"}},
            {{"gains", "vector", "[2, 2, 2]", "K_hdg, K_dst, K_tng, 1/s"},
             {"reach", "vector", "[0.6, 0]", "desired gripper position in R, m"},
             {"heading", "number", "0", "desired gripper heading in R, rad"},
             {"max_speed", "number", "1.5", "limit of the commanded speed, m/s"},
             {"max_rate", "number", "1.5", "limit of the commanded turn rate, rad/s"}}};
  }

  void output(const Context& c) const override {
    const Vector3 base = c.input(0);
    const Vector3 gripper = c.input(1);
    const Vector2 measured = rotation(base(0)).transpose() * (gripper.tail<2>() - base.tail<2>());
    Vector3 error;
    error << wrap_angle(gripper(0) - base(0) - heading_), measured - reach_;
    Vector3 command = gains_.cwiseProduct(error);
    command(0) = std::clamp(command(0), -max_rate_, max_rate_);
    const double speed = command.tail<2>().norm();
    if (speed > max_speed_) command.tail<2>() *= max_speed_ / speed;
    c.output(0) = command;
  }

 private:
  Vector3 gains_;
  Vector2 reach_;
  double heading_, max_speed_, max_rate_;
};

TANDEM_REGISTER_BLOCK(BaseFollower)

}  // namespace tandem::phri
