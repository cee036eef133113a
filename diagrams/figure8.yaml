# Figure 8 of Mörtl et al. (2012), "The role of roles": the robot's interaction control with
# its effort-role behaviour, closed around simulated plants (table, robot, wrist sensor) and a
# simulated human, on a course like Figure 12 (8 m x 8 m, four parking configurations and
# back). One wiring for the three conditions: the effort-role behaviour is the subsystem
# effort_role.yaml, whose `condition` picks the role allocation (0 CRA, 1 WPRA, 2 DPRA);
# figure8_cra.yaml, figure8_wpra.yaml and figure8_dpra.yaml extend this file and set it.
# Numbers are from section 5 of the paper unless noted.
name: figure8
rate: 1000
duration: 240              # upper bound; the run stops when the course is complete
# RK4 with two substeps per tick: the cheapest solver whose metrics stay within 1e-4 of CVODE at
# rtol 1e-10 in all three conditions (tools/compare-solvers; README, Solvers of the diagrams).
solver: {method: ode4, substeps: 2}
parameters:
  condition: 1
  # Parking configurations (x m, y m, phi rad): start, p1..p4, back to the start.
  course: [[1.5, 1.2, 0.0], [1.5, 5.0, 0.0], [4.6, 6.0, -1.5708], [6.0, 3.2, 0.0],
           [4.0, 1.6, -1.5708], [1.5, 1.2, 0.0]]
  # Obstacles (x_min, y_min, x_max, y_max, m) of the 8 m x 8 m area, like the grey regions of
  # Figure 12 (whose exact layout the paper does not give): the course runs between them. No
  # block reads them; Figure 12 draws them and tests/test_figure8.cpp checks the table clears them.
  obstacles: [[3.0, 3.0, 4.6, 4.2], [0.0, 7.0, 1.2, 8.0], [6.8, 0.0, 8.0, 1.2]]
  plan_speed: 0.5          # m/s, the robot's planned peak speed
  plan_profile: minimum_jerk  # per leg, as observed in human pairs (docs/study-results.md)
  dwell: 1.0               # s in each parking configuration
  grasp_human: [0.0, 0.9]  # r_1c: the human holds the end at y^C = -0.9 m
  grasp_robot: [0.0, -0.9] # r_2c: the robot holds the end at y^C = +0.9 m
  table_mass: [13.5, 44.0, 44.0]     # M_c (section 5.1)
  robot_mass: [0.4, 20.0, 20.0]      # M_r (eq. 21)
  robot_damping: [10.0, 100.0, 100.0] # D_r (eq. 21)
  follower_gains: [3.0, 3.0, 3.0]    # K_hdg, K_dst, K_tng of eq. 22, 1/s (not in the paper)
  # The simulated human (see blocks/phri/simulated_human.cpp for the sources of the values).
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
  # --- shared plan, inverse dynamics (eq. 24), impedance (eq. 25), their sum (eq. 23)
  plan: {type: path_plan, parking: $course, speed: $plan_speed, profile: $plan_profile,
         dwell: $dwell}
  dynamics: {type: inverse_dynamics, mass: $table_mass, robot_mass: $robot_mass,
             robot_damping: $robot_damping, grasp_robot: $grasp_robot}
  impedance: {type: impedance, stiffness: [200, 200, 200], damping: [50, 50, 50]}
  desired_wrench: {type: sum, signs: "++"}
  # --- effort-role behaviour (the grey box): role allocation, sharing policy and strategy
  role: {type: subsystem, file: effort_role.yaml, condition: $condition,
         grasp_human: $grasp_human, grasp_robot: $grasp_robot}
  # --- human-input estimation (eq. 20) on the measured motion
  acceleration: {type: discrete_derivative, width: 3}
  estimator: {type: human_estimator, mass: $table_mass, grasp_human: $grasp_human,
              grasp_robot: $grasp_robot}
  # --- admittance control (eq. 21) and the base's P-controllers (eq. 22)
  admittance: {type: admittance, robot_mass: $robot_mass, robot_damping: $robot_damping,
               x0: [0.0, 1.5, 2.1]}
  follower: {type: base_follower, gains: $follower_gains, reach: [0.6, 0.0], heading: 1.5708}
  # --- plants: robot, wrist sensor, table (eq. 1), and the human
  robot: {type: mobile_manipulator, base_x0: [-1.5708, 1.5, 2.7], gripper_x0: [0.0, 1.5, 2.1]}
  sensor: {type: wrist_sensor, grasp_robot: $grasp_robot}
  table: {type: table, mass: $table_mass, x0: [0.0, 1.5, 1.2], grasp_human: $grasp_human,
          grasp_robot: $grasp_robot}
  human: {type: simulated_human, parking: $course, dwell: $dwell, speed: $human_speed,
          reaction_delay: $human_delay, bandwidth: $human_bandwidth, noise: $human_noise,
          stiffness: $human_stiffness, damping: $human_damping, adaptation_time: $human_adaptation,
          disagreement_rate: $human_disagreement_rate, seed: $human_seed}
  # --- measures of section 6.1, and the end of the run
  metrics: {type: effort_metrics, grasp_human: $grasp_human, grasp_robot: $grasp_robot}
  finished: {type: stop}
wires:
  - table.pose -> plan.pose
  - table.pose -> dynamics.pose
  - plan.velocity -> dynamics.velocity
  - plan.acceleration -> dynamics.acceleration
  - plan.pose -> impedance.pose_desired
  - plan.velocity -> impedance.velocity_desired
  - table.pose -> impedance.pose
  - table.velocity -> impedance.velocity
  - dynamics.wrench -> desired_wrench.u1
  - impedance.wrench -> desired_wrench.u2
  - desired_wrench.y -> role.wrench
  - table.pose -> role.pose
  - estimator.human_y -> role.human
  - table.velocity -> acceleration.u
  - table.pose -> estimator.pose
  - table.velocity -> estimator.velocity
  - acceleration.y -> estimator.acceleration
  - sensor.wrench -> estimator.robot
  - role.robot -> admittance.command
  - sensor.wrench -> admittance.measured
  - robot.base_pose -> follower.base_pose
  - robot.gripper_pose -> follower.gripper_pose
  - admittance.pose -> robot.pose_command
  - admittance.velocity -> robot.velocity_command
  - follower.command -> robot.base_command
  - sensor.wrench -> robot.wrench
  - robot.gripper_pose -> sensor.gripper_pose
  - robot.gripper_velocity -> sensor.gripper_velocity
  - table.pose -> sensor.pose
  - table.velocity -> sensor.velocity
  - human.force -> table.human
  - sensor.wrench -> table.robot
  - table.pose -> human.pose
  - table.velocity -> human.velocity
  - human.force -> metrics.human
  - sensor.wrench -> metrics.robot
  - table.pose -> metrics.pose
  - table.velocity -> metrics.velocity
  - role.alpha -> metrics.alpha
  - plan.done -> metrics.done
  - role.robot -> metrics.robot_applied
  - plan.done -> finished.u
log:
  file: figure8.csv
  signals: [table.pose, table.velocity, plan.pose, plan.progress, human.force, sensor.wrench,
            estimator.human_y, role.expected, role.alpha, robot.base_pose, robot.reach]
