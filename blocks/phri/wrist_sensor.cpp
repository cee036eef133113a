/// wrist_sensor: the robot's wrist force/torque sensor and grasp flange as a stiff
/// spring-damper between the gripper and the table's grasp point (DESIGN.md, "Coupling").

#include "phri_parameters.hpp"
#include "tandem/registry.hpp"

namespace tandem::phri {

/// Wrench the robot applies to the table at its grasp, which is also what the sensor measures
/// (u_2,m of eq. 20, 21): w = K (x_g - x_2) + D (x_g' - x_2'), with x_2, x_2' the table's grasp
/// pose and velocity from eq. 4-5 and x_g the gripper pose. The heading error is wrapped.
/// A stiff sensor makes the coupled plant stiff; that is what CVODE BDF is for.
/// Ports: inputs `gripper_pose`, `gripper_velocity` (3 each), `pose`, `velocity` (3 each: the
/// table); output `wrench` (3: torque N m, fx N, fy N, inertial).
/// Parameters: `stiffness` (3: N m/rad, N/m, N/m), `damping` (3: N m s/rad, N s/m, N s/m),
/// `grasp_robot` (2: r_2c, m).
class WristSensor final : public Block {
 public:
  explicit WristSensor(const Parameters& p)
      : stiffness_(positive_vector<3>(p, "stiffness", Vector3(2.0e3, 1.0e6, 1.0e6))),
        damping_(positive_vector<3>(p, "damping", Vector3(5.0, 2.0e3, 2.0e3))),
        grasp_(fixed_vector<2>(p, "grasp_robot", Vector2(0.0, -0.9))) {
    declare_input("gripper_pose", 3);
    declare_input("gripper_velocity", 3);
    declare_input("pose", 3);
    declare_input("velocity", 3);
    declare_output("wrench", 3);
  }

  static BlockInfo info() {
    return {"wrist_sensor",
            "stiff spring-damper wrist sensor between gripper and table grasp",
            {{"gripper_pose", "3", "gripper pose"},
             {"gripper_velocity", "3", "gripper velocity"},
             {"pose", "3", "table pose"},
             {"velocity", "3", "table velocity"}},
            {{"wrench", "3", "wrench applied to the table (= measured), inertial"}},
            {{"stiffness", "vector", "[2e3, 1e6, 1e6]", "N m/rad, N/m, N/m"},
             {"damping", "vector", "[5, 2e3, 2e3]", "N m s/rad, N s/m, N s/m"},
             {"grasp_robot", "vector", "[0, -0.9]", "r_2c, object frame, m"}}};
  }

  void output(const Context& c) const override {
    const Vector3 table_pose = c.input(2);
    const Vector3 grasp = grasp_pose(table_pose, grasp_);
    const Vector3 grasp_rate = grasp_velocity(table_pose, c.input(3), grasp_);
    Vector3 stretch = Vector3(c.input(0)) - grasp;
    stretch(0) = wrap_angle(stretch(0));
    c.output(0) =
        stiffness_.cwiseProduct(stretch) + damping_.cwiseProduct(Vector3(c.input(1)) - grasp_rate);
  }

 private:
  Vector3 stiffness_, damping_;
  Vector2 grasp_;
};

TANDEM_REGISTER_BLOCK(WristSensor)

}  // namespace tandem::phri
