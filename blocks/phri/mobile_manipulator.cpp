/// mobile_manipulator: the robot plant, an omnidirectional base under velocity control
/// carrying an arm that is a stiff position servo of its gripper (paper section 5.1, Fig. 9).

#include <algorithm>

#include "phri_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Robot plant. The base follows its velocity command (robot frame R) with a first-order lag;
/// the gripper is a mass driven by a PD position servo toward the commanded pose, disturbed
/// by the reaction of the wrench it applies to the table. The commanded gripper position is
/// clamped to the arm's workspace box in the base frame, as the arm's controller would.
/// Ports: inputs `pose_command`, `velocity_command` (3 each: gripper pose and velocity from
/// the admittance controller, inertial), `base_command` (3: base velocity phi', x', y' in R,
/// from base_follower), `wrench` (3: wrench the gripper applies to the table); outputs
/// `gripper_pose`, `gripper_velocity` (3 each, inertial), `base_pose` (3, inertial), `reach`
/// (2: gripper position in the base frame, m).
/// Parameters: `base_x0` (3), `gripper_x0` (3), `gripper_mass` (3: kg m^2, kg, kg),
/// `servo_frequency` (Hz), `servo_damping` (ratio), `base_time_constant` (s), `workspace`
/// (4: x_min, x_max, y_min, y_max of the gripper in the base frame, m).
class MobileManipulator final : public Block {
 public:
  explicit MobileManipulator(const Parameters& p)
      : base_x0_(fixed_vector<3>(p, "base_x0")),
        gripper_x0_(fixed_vector<3>(p, "gripper_x0")),
        gripper_mass_(positive_vector<3>(p, "gripper_mass", Vector3(0.05, 3.0, 3.0))),
        workspace_(fixed_vector<4>(p, "workspace", Eigen::Vector4d(0.2, 1.0, -0.5, 0.5))) {
    const double frequency = p.number("servo_frequency", 20.0);
    const double ratio = p.number("servo_damping", 0.7);
    base_time_constant_ = p.number("base_time_constant", 0.1);
    if (frequency <= 0) p.fail("servo_frequency", "must be positive");
    if (ratio <= 0) p.fail("servo_damping", "must be positive");
    if (base_time_constant_ <= 0) p.fail("base_time_constant", "must be positive");
    if (workspace_(0) >= workspace_(1) || workspace_(2) >= workspace_(3))
      p.fail("workspace", "expected x_min < x_max and y_min < y_max");
    const double omega = 2.0 * M_PI * frequency;
    servo_stiffness_ = gripper_mass_ * omega * omega;
    servo_damping_ = gripper_mass_ * (2.0 * ratio * omega);
    declare_input("pose_command", 3, false);
    declare_input("velocity_command", 3, false);
    declare_input("base_command", 3, false);
    declare_input("wrench", 3, false);
    declare_output("gripper_pose", 3);
    declare_output("gripper_velocity", 3);
    declare_output("base_pose", 3);
    declare_output("reach", 2);
    declare_continuous_state(12);  // base pose, base velocity (inertial), gripper pose, velocity
    set_sample_time(SampleTime::continuous());
  }

  static BlockInfo info() {
    return {"mobile_manipulator",
            "omnidirectional base with a position-servoed arm (robot plant)",
            {{"pose_command", "3", "commanded gripper pose, inertial"},
             {"velocity_command", "3", "commanded gripper velocity, inertial"},
             {"base_command", "3", "base velocity in the robot frame"},
             {"wrench", "3", "wrench applied by the gripper to the table"}},
            {{"gripper_pose", "3", "gripper pose, inertial"},
             {"gripper_velocity", "3", "gripper velocity, inertial"},
             {"base_pose", "3", "base pose, inertial"},
             {"reach", "2", "gripper position in the base frame, m"}},
            {{"base_x0", "vector", "", "initial base pose"},
             {"gripper_x0", "vector", "", "initial gripper pose"},
             {"gripper_mass", "vector", "[0.05, 3, 3]", "kg m^2, kg, kg"},
             {"servo_frequency", "number", "20", "arm servo bandwidth, Hz"},
             {"servo_damping", "number", "0.7", "arm servo damping ratio"},
             {"base_time_constant", "number", "0.1", "base velocity lag, s"},
             {"workspace", "vector", "[0.2, 1.0, -0.5, 0.5]",
              "gripper box in the base frame: x_min, x_max, y_min, y_max, m"}}};
  }

  void initialize(const Context& c) const override {
    auto x = c.initial_continuous_state();
    x.setZero();
    x.segment<3>(0) = base_x0_;
    x.segment<3>(6) = gripper_x0_;
  }

  void output(const Context& c) const override {
    const auto x = c.continuous_state();
    c.output(0) = x.segment<3>(6);
    c.output(1) = x.segment<3>(9);
    c.output(2) = x.segment<3>(0);
    c.output(3) = reach(x.segment<3>(0), x.segment<2>(7));
  }

  void derivatives(const Context& c) const override {
    const auto x = c.continuous_state();
    const Vector3 base = x.segment<3>(0);
    const Vector3 base_velocity = x.segment<3>(3);
    const Vector3 gripper = x.segment<3>(6);
    const Vector3 gripper_velocity = x.segment<3>(9);
    // Base: the command is in the robot frame; the state is inertial.
    Vector3 commanded = c.input(2);
    commanded.tail<2>() = rotation(base(0)) * commanded.tail<2>();
    // Arm: clamp the commanded gripper position to the workspace box of the base frame.
    Vector3 target = c.input(0);
    const Vector2 local = reach(base, target.tail<2>());
    const Vector2 clamped(std::clamp(local(0), workspace_(0), workspace_(1)),
                          std::clamp(local(1), workspace_(2), workspace_(3)));
    target.tail<2>() = base.tail<2>() + rotation(base(0)) * clamped;
    Vector3 error = target - gripper;
    error(0) = wrap_angle(error(0));
    const Vector3 force = servo_stiffness_.cwiseProduct(error) +
                          servo_damping_.cwiseProduct(Vector3(c.input(1)) - gripper_velocity) -
                          Vector3(c.input(3));
    auto xdot = c.derivative();
    xdot.segment<3>(0) = base_velocity;
    xdot.segment<3>(3) = (commanded - base_velocity) / base_time_constant_;
    xdot.segment<3>(6) = gripper_velocity;
    xdot.segment<3>(9) = force.cwiseQuotient(gripper_mass_);
  }

 private:
  static Vector2 reach(const Vector3& base, const Vector2& position) {
    return rotation(base(0)).transpose() * (position - base.tail<2>());
  }

  Vector3 base_x0_, gripper_x0_, gripper_mass_;
  Eigen::Vector4d workspace_;
  Vector3 servo_stiffness_, servo_damping_;
  double base_time_constant_ = 0.1;
};

TANDEM_REGISTER_BLOCK(MobileManipulator)

}  // namespace tandem::phri
