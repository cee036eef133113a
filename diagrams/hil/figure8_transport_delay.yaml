# Figure 8 (figure8.yaml) in one process with the transport delay of the lockstep split
# (controller.yaml + robot.yaml): a unit delay on every signal the two halves exchange, each
# starting from the value udp_receive outputs before the first packet. The split run computes
# the same equations in two processes, so its metrics match this diagram's to the solver's
# tolerance; what separates both from figure8.yaml is the delay (tests/hil checks both).
name: figure8_transport_delay
rate: 1000
duration: 240
solver: {method: ode4, substeps: 2}  # as figure8.yaml (tools/compare-solvers)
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
  human_speed: 0.5
  human_delay: 0.15
  human_bandwidth: 3.0
  human_noise: 1.5
  human_stiffness: 300.0
  human_damping: 80.0
  human_adaptation: 1.0
  human_disagreement_rate: 0.05
  human_seed: 1
blocks:
  # --- the controller, as in controller.yaml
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
  metrics: {type: effort_metrics, grasp_human: $grasp_human, grasp_robot: $grasp_robot}
  finished: {type: stop}
  # --- the plants and the human, as in robot.yaml
  robot: {type: mobile_manipulator, base_x0: [-1.5708, 1.5, 2.7], gripper_x0: [0.0, 1.5, 2.1]}
  sensor: {type: wrist_sensor, grasp_robot: $grasp_robot}
  table: {type: table, mass: $table_mass, x0: [0.0, 1.5, 1.2], grasp_human: $grasp_human,
          grasp_robot: $grasp_robot}
  human: {type: simulated_human, parking: $course, dwell: $dwell, speed: $human_speed,
          reaction_delay: $human_delay, bandwidth: $human_bandwidth, noise: $human_noise,
          stiffness: $human_stiffness, damping: $human_damping, adaptation_time: $human_adaptation,
          disagreement_rate: $human_disagreement_rate, seed: $human_seed}
  # --- the link: robot to controller (udp_receive from_robot's initial values)
  pose_link: {type: unit_delay, x0: [0.0, 1.5, 1.2]}
  velocity_link: {type: unit_delay, width: 3}
  wrench_link: {type: unit_delay, width: 3}
  human_link: {type: unit_delay, width: 2}
  base_link: {type: unit_delay, x0: [-1.5708, 1.5, 2.7]}
  gripper_link: {type: unit_delay, x0: [0.0, 1.5, 2.1]}
  # --- controller to robot (udp_receive from_controller's initial values)
  pose_command_link: {type: unit_delay, x0: [0.0, 1.5, 2.1]}
  velocity_command_link: {type: unit_delay, width: 3}
  base_command_link: {type: unit_delay, width: 3}
wires:
  - table.pose -> pose_link.u
  - table.velocity -> velocity_link.u
  - sensor.wrench -> wrench_link.u
  - human.force -> human_link.u
  - robot.base_pose -> base_link.u
  - robot.gripper_pose -> gripper_link.u
  - admittance.pose -> pose_command_link.u
  - admittance.velocity -> velocity_command_link.u
  - follower.command -> base_command_link.u
  # the controller's wiring of controller.yaml, from the delayed plant signals
  - pose_link.y -> plan.pose
  - pose_link.y -> dynamics.pose
  - plan.velocity -> dynamics.velocity
  - plan.acceleration -> dynamics.acceleration
  - plan.pose -> impedance.pose_desired
  - plan.velocity -> impedance.velocity_desired
  - pose_link.y -> impedance.pose
  - velocity_link.y -> impedance.velocity
  - dynamics.wrench -> desired_wrench.u1
  - impedance.wrench -> desired_wrench.u2
  - desired_wrench.y -> role.wrench
  - pose_link.y -> role.pose
  - estimator.human_y -> role.human
  - velocity_link.y -> acceleration.u
  - pose_link.y -> estimator.pose
  - velocity_link.y -> estimator.velocity
  - acceleration.y -> estimator.acceleration
  - wrench_link.y -> estimator.robot
  - role.robot -> admittance.command
  - wrench_link.y -> admittance.measured
  - base_link.y -> follower.base_pose
  - gripper_link.y -> follower.gripper_pose
  - human_link.y -> metrics.human
  - wrench_link.y -> metrics.robot
  - pose_link.y -> metrics.pose
  - velocity_link.y -> metrics.velocity
  - role.alpha -> metrics.alpha
  - role.robot -> metrics.robot_applied
  - plan.done -> metrics.done
  - plan.done -> finished.u
  # the plants' wiring of robot.yaml, from the delayed commands
  - pose_command_link.y -> robot.pose_command
  - velocity_command_link.y -> robot.velocity_command
  - base_command_link.y -> robot.base_command
  - sensor.wrench -> robot.wrench
  - robot.gripper_pose -> sensor.gripper_pose
  - robot.gripper_velocity -> sensor.gripper_velocity
  - table.pose -> sensor.pose
  - table.velocity -> sensor.velocity
  - human.force -> table.human
  - sensor.wrench -> table.robot
  - table.pose -> human.pose
  - table.velocity -> human.velocity
log:
  file: figure8_transport_delay.csv
  signals: [table.pose, table.velocity, plan.pose, plan.progress, human.force, sensor.wrench,
            estimator.human_y, role.expected, role.alpha, admittance.pose]
