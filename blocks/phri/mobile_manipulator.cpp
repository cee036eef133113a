/// mobile_manipulator: the robot plant, an omnidirectional base under velocity control
/// carrying an arm that is a stiff position servo of its gripper (paper section 5.1, Fig. 9).

#include <vector>

#include "mobile_manipulator_model.hpp"
#include "phri_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Robot plant. The base follows its velocity command (robot frame R) with a first-order lag;
/// the gripper is a mass driven by a PD position servo toward the commanded pose, disturbed
/// by the reaction of the wrench it applies to the table. The commanded gripper position is
/// clamped to the arm's workspace box in the base frame, as the arm's controller would.
/// The servo's gains follow from its bandwidth and damping ratio, per axis K = m omega^2 and
/// D = 2 zeta omega m with omega = 2 pi servo_frequency, zeta = servo_damping and m the
/// gripper's mass. The inputs act only through the state (no direct feed-through). Continuous.
class MobileManipulator final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("mobile_manipulator")
        .summary("omnidirectional base with a position-servoed arm (robot plant)");
    d.input("pose_command", 3, "commanded gripper pose (rad, m, m), inertial, from admittance")
        .no_feedthrough();
    d.input("velocity_command", 3,
            "commanded gripper velocity (rad/s, m/s, m/s), inertial, from admittance")
        .no_feedthrough();
    d.input("base_command", 3, "base velocity (rad/s, m/s, m/s) in the robot frame R")
        .no_feedthrough();
    d.input("wrench", 3, "wrench applied by the gripper to the table (N m, N, N)").no_feedthrough();
    d.output("gripper_pose", 3, "gripper pose (rad, m, m), inertial").unit("rad, m, m");
    d.output("gripper_velocity", 3, "gripper velocity (rad/s, m/s, m/s), inertial")
        .unit("rad/s, m/s, m/s");
    d.output("base_pose", 3, "base pose (rad, m, m), inertial").unit("rad, m, m");
    d.output("reach", 2, "gripper position in the base frame (m)").unit("m");
    d.vector("base_x0").unit("rad, m, m").size(3).doc("initial base pose");
    d.vector("gripper_x0").unit("rad, m, m").size(3).doc("initial gripper pose");
    d.vector("gripper_mass")
        .default_value(std::vector<double>{0.05, 3.0, 3.0})
        .unit("kg m^2, kg, kg")
        .size(3)
        .positive()
        .doc("inertia and mass of the gripper");
    d.number("servo_frequency")
        .default_value(20.0)
        .unit("Hz")
        .positive()
        .doc("arm servo bandwidth");
    d.number("servo_damping").default_value(0.7).positive().doc("arm servo damping ratio");
    d.parameter("base_time_constant", &MobileManipulator::base_time_constant_)
        .default_value(0.1)
        .unit("s")
        .positive()
        .doc("base velocity lag");
    d.vector("workspace")
        .default_value(std::vector<double>{0.2, 1.0, -0.5, 0.5})
        .unit("m")
        .size(4)
        .doc("gripper box in the base frame: x_min, x_max, y_min, y_max");
  }

  explicit MobileManipulator(const Parameters& p)
      : base_x0_(fixed_vector<3>(p, "base_x0")),
        gripper_x0_(fixed_vector<3>(p, "gripper_x0")),
        gripper_mass_(fixed_vector<3>(p, "gripper_mass")),
        workspace_(fixed_vector<4>(p, "workspace")) {
    p.configure(*this);
    if (workspace_(0) >= workspace_(1) || workspace_(2) >= workspace_(3))
      p.fail("workspace", "expected x_min < x_max and y_min < y_max");
    model_ = MobileManipulatorModel::with_servo(gripper_mass_, p.number("servo_frequency"),
                                                p.number("servo_damping"), base_time_constant_,
                                                workspace_);
    declare_continuous_state(12);  // base pose, base velocity (inertial), gripper pose, velocity
    set_sample_time(SampleTime::continuous());
  }

  void initialize(const Context& c) const override {
    auto x = c.initial_continuous_state();
    x.setZero();
    x.segment<3>(0) = base_x0_;
    x.segment<3>(6) = gripper_x0_;
  }

  void output(const Context& c) const override {
    const auto x = c.continuous_state<12>();
    c.output<3>(0) = x.segment<3>(6);
    c.output<3>(1) = x.segment<3>(9);
    c.output<3>(2) = x.segment<3>(0);
    // The reach goes to logs and plots: no block of a solver's minor steps reads it in Figure 8.
    if (c.output_needed(3))
      c.output<2>(3) = MobileManipulatorModel::reach(x.segment<3>(0), x.segment<2>(7));
  }

  void derivatives(const Context& c) const override {
    c.derivative<12>() = model_.derivative(c.continuous_state<12>(), c.input<3>(0), c.input<3>(1),
                                           c.input<3>(2), c.input<3>(3));
  }

 private:
  Vector3 base_x0_, gripper_x0_, gripper_mass_;
  Eigen::Vector4d workspace_;
  double base_time_constant_ = 0.1;
  MobileManipulatorModel model_{};
};

TANDEM_REGISTER_BLOCK(MobileManipulator)

}  // namespace tandem::phri
