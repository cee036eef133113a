/// wrist_sensor: the robot's wrist force/torque sensor and grasp flange as a stiff
/// spring-damper between the gripper and the table's grasp point (docs/design.md, "Coupling").

#include <vector>

#include "phri_parameters.hpp"
#include "tandem/registry.hpp"
#include "wrist_sensor_model.hpp"

namespace tandem::phri {

/// Wrench the robot applies to the table at its grasp, which is also what the sensor measures
/// (u_2,m of eq. 20, 21): w = K (x_g - x_2) + D (x_g' - x_2'), with x_2, x_2' the table's grasp
/// pose and velocity from eq. 4-5 and x_g the gripper pose. The heading error is wrapped.
/// A stiff sensor makes the coupled plant stiff; that is what CVODE BDF is for.
/// All inputs feed through; inherited sample time.
class WristSensor final : public Block {
 public:
  static void declare(BlockDeclaration& d) {
    d.type("wrist_sensor")
        .summary("stiff spring-damper wrist sensor between gripper and table grasp");
    d.input("gripper_pose", 3, "gripper pose x_g (rad, m, m), inertial");
    d.input("gripper_velocity", 3, "gripper velocity x_g' (rad/s, m/s, m/s), inertial");
    d.input("pose", 3, "table pose (rad, m, m)");
    d.input("velocity", 3, "table velocity (rad/s, m/s, m/s)");
    d.output("wrench", 3, "wrench applied to the table (= measured) (N m, N, N), inertial");
    d.vector("stiffness")
        .default_value(std::vector<double>{2.0e3, 1.0e6, 1.0e6})
        .unit("N m/rad, N/m, N/m")
        .size(3)
        .positive()
        .doc("diagonal of K");
    d.vector("damping")
        .default_value(std::vector<double>{5.0, 2.0e3, 2.0e3})
        .unit("N m s/rad, N s/m, N s/m")
        .size(3)
        .positive()
        .doc("diagonal of D");
    declare_grasp_robot(d);
  }

  explicit WristSensor(const Parameters& p)
      : model_{fixed_vector<3>(p, "stiffness"), fixed_vector<3>(p, "damping"),
               read_grasp_robot(p)} {
    p.configure(*this);
  }

  void output(const Context& c) const override {
    c.output<3>(0) = model_.wrench(c.input<3>(0), c.input<3>(1), c.input<3>(2), c.input<3>(3));
  }

 private:
  WristSensorModel model_;
};

TANDEM_REGISTER_BLOCK(WristSensor)

}  // namespace tandem::phri
