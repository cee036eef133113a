# The controller half of Figure 8 (figure8.yaml), as it would run against a robot: plan,
# inverse dynamics, impedance, the effort-role behaviour, human-input estimation, admittance and
# the base follower, and the section 6.1 measures. It receives the plant's signals from
# robot.yaml (or a robot) over UDP and sends back the commands; tools/run-hil starts both.
# The parameters are figure8.yaml's (condition 1, WPRA); keep them equal to compare the runs.
#
# In lockstep (the default) each side outputs at tick k the other's packet of tick k - 1: one
# tick of transport delay each way, which figure8_transport_delay.yaml reproduces in one process.
name: hil_controller
rate: 1000
duration: 240              # upper bound; the run stops when the course is complete
solver: {method: ode4, substeps: 2}  # unused: every block here is discrete
parameters:
  condition: 1
  course: [[1.5, 1.2, 0.0], [1.5, 5.0, 0.0], [4.6, 6.0, -1.5708], [6.0, 3.2, 0.0],
           [4.0, 1.6, -1.5708], [1.5, 1.2, 0.0]]
  plan_speed: 0.5
  plan_profile: minimum_jerk  # as diagrams/figure8.yaml
  dwell: 1.0
  grasp_human: [0.0, 0.9]
  grasp_robot: [0.0, -0.9]
  table_mass: [13.5, 44.0, 44.0]
  robot_mass: [0.4, 20.0, 20.0]
  robot_damping: [10.0, 100.0, 100.0]
  follower_gains: [3.0, 3.0, 3.0]
  # The link: this side receives on controller_port and sends to robot_address:robot_port.
  controller_port: 47101
  robot_address: 127.0.0.1
  robot_port: 47102
  lockstep: true
  on_missing: hold         # latest mode only: a tick without a packet from the robot
blocks:
  # --- from the robot: table pose and velocity, measured wrench, measured human force, base and
  # gripper pose; before the first packet, the initial state of figure8.yaml's plants
  from_robot: {type: udp_receive, port: $controller_port, widths: [3, 3, 3, 2, 3, 3],
               lockstep: $lockstep, on_missing: $on_missing,
               initial: [0.0, 1.5, 1.2, 0, 0, 0, 0, 0, 0, 0, 0,
                         -1.5708, 1.5, 2.7, 0.0, 1.5, 2.1]}
  # --- the controller of figure8.yaml
  plan: {type: path_plan, parking: $course, speed: $plan_speed, profile: $plan_profile,
         dwell: $dwell}
  dynamics: {type: inverse_dynamics, mass: $table_mass, robot_mass: $robot_mass,
             robot_damping: $robot_damping, grasp_robot: $grasp_robot}
  impedance: {type: impedance, stiffness: [200, 200, 200], damping: [50, 50, 50]}
  desired_wrench: {type: sum, signs: "++"}
  role: {type: subsystem, file: ../effort_role.yaml, condition: $condition,
         grasp_human: $grasp_human, grasp_robot: $grasp_robot}
  acceleration: {type: discrete_derivative, width: 3}
  estimator: {type: human_estimator, mass: $table_mass, grasp_human: $grasp_human,
              grasp_robot: $grasp_robot}
  admittance: {type: admittance, robot_mass: $robot_mass, robot_damping: $robot_damping,
               x0: [0.0, 1.5, 2.1]}
  follower: {type: base_follower, gains: $follower_gains, reach: [0.6, 0.0], heading: 1.5708}
  # --- the measures live here, where a real robot's data arrives too; the course's end
  metrics: {type: effort_metrics, grasp_human: $grasp_human, grasp_robot: $grasp_robot}
  finished: {type: stop}
  # --- to the robot: gripper pose and velocity commands, base command, course done
  to_robot: {type: udp_send, address: $robot_address, port: $robot_port, widths: [3, 3, 3, 1],
             lockstep: $lockstep}
wires:
  - from_robot.y1 -> plan.pose
  - from_robot.y1 -> dynamics.pose
  - plan.velocity -> dynamics.velocity
  - plan.acceleration -> dynamics.acceleration
  - plan.pose -> impedance.pose_desired
  - plan.velocity -> impedance.velocity_desired
  - from_robot.y1 -> impedance.pose
  - from_robot.y2 -> impedance.velocity
  - dynamics.wrench -> desired_wrench.u1
  - impedance.wrench -> desired_wrench.u2
  - desired_wrench.y -> role.wrench
  - from_robot.y1 -> role.pose
  - estimator.human_y -> role.human
  - from_robot.y2 -> acceleration.u
  - from_robot.y1 -> estimator.pose
  - from_robot.y2 -> estimator.velocity
  - acceleration.y -> estimator.acceleration
  - from_robot.y3 -> estimator.robot
  - role.robot -> admittance.command
  - from_robot.y3 -> admittance.measured
  - from_robot.y5 -> follower.base_pose
  - from_robot.y6 -> follower.gripper_pose
  - from_robot.y4 -> metrics.human
  - from_robot.y3 -> metrics.robot
  - from_robot.y1 -> metrics.pose
  - from_robot.y2 -> metrics.velocity
  - role.alpha -> metrics.alpha
  - role.robot -> metrics.robot_applied
  - plan.done -> metrics.done
  - plan.done -> finished.u
  - admittance.pose -> to_robot.u1
  - admittance.velocity -> to_robot.u2
  - follower.command -> to_robot.u3
  - plan.done -> to_robot.u4
log:
  file: hil_controller.csv
  signals: [from_robot.y1, from_robot.y2, plan.pose, plan.progress, from_robot.y4, from_robot.y3,
            estimator.human_y, role.expected, role.alpha, admittance.pose]
