# The robot half of Figure 8 (figure8.yaml): the plants (mobile manipulator, wrist sensor,
# table) and the simulated human, standing in for a robot and its operator. It receives the
# commands of controller.yaml over UDP and sends back what a robot measures; tools/run-hil
# starts both. The parameters are figure8.yaml's.
name: hil_robot
rate: 1000
duration: 240              # upper bound; the run stops when the controller says the course is done
solver: {method: ode4, substeps: 2}  # the plants of figure8.yaml, on its solver
parameters:
  course: [[1.5, 1.2, 0.0], [1.5, 5.0, 0.0], [4.6, 6.0, -1.5708], [6.0, 3.2, 0.0],
           [4.0, 1.6, -1.5708], [1.5, 1.2, 0.0]]
  dwell: 1.0
  grasp_human: [0.0, 0.9]
  grasp_robot: [0.0, -0.9]
  table_mass: [13.5, 44.0, 44.0]
  human_speed: 0.5
  human_delay: 0.15
  human_bandwidth: 3.0
  human_noise: 1.5
  human_stiffness: 300.0
  human_damping: 80.0
  human_adaptation: 1.0
  human_disagreement_rate: 0.05
  human_seed: 1
  # The link: this side receives on robot_port and sends to controller_address:controller_port.
  robot_port: 47102
  controller_address: 127.0.0.1
  controller_port: 47101
  lockstep: true
  on_missing: hold         # latest mode only: a tick without a packet from the controller
blocks:
  # --- from the controller: gripper pose and velocity commands, base command, course done;
  # before the first packet, admittance's initial pose and no motion
  from_controller: {type: udp_receive, port: $robot_port, widths: [3, 3, 3, 1],
                    lockstep: $lockstep, on_missing: $on_missing,
                    initial: [0.0, 1.5, 2.1, 0, 0, 0, 0, 0, 0, 0]}
  # --- the plants and the human of figure8.yaml
  robot: {type: mobile_manipulator, base_x0: [-1.5708, 1.5, 2.7], gripper_x0: [0.0, 1.5, 2.1]}
  sensor: {type: wrist_sensor, grasp_robot: $grasp_robot}
  table: {type: table, mass: $table_mass, x0: [0.0, 1.5, 1.2], grasp_human: $grasp_human,
          grasp_robot: $grasp_robot}
  human: {type: simulated_human, parking: $course, dwell: $dwell, speed: $human_speed,
          reaction_delay: $human_delay, bandwidth: $human_bandwidth, noise: $human_noise,
          stiffness: $human_stiffness, damping: $human_damping, adaptation_time: $human_adaptation,
          disagreement_rate: $human_disagreement_rate, seed: $human_seed}
  finished: {type: stop}
  # --- to the controller: table pose and velocity, measured wrench, human force, base and
  # gripper pose
  to_controller: {type: udp_send, address: $controller_address, port: $controller_port,
                  widths: [3, 3, 3, 2, 3, 3], lockstep: $lockstep}
wires:
  - from_controller.y1 -> robot.pose_command
  - from_controller.y2 -> robot.velocity_command
  - from_controller.y3 -> robot.base_command
  - from_controller.y4 -> finished.u
  - sensor.wrench -> robot.wrench
  - robot.gripper_pose -> sensor.gripper_pose
  - robot.gripper_velocity -> sensor.gripper_velocity
  - table.pose -> sensor.pose
  - table.velocity -> sensor.velocity
  - human.force -> table.human
  - sensor.wrench -> table.robot
  - table.pose -> human.pose
  - table.velocity -> human.velocity
  - table.pose -> to_controller.u1
  - table.velocity -> to_controller.u2
  - sensor.wrench -> to_controller.u3
  - human.force -> to_controller.u4
  - robot.base_pose -> to_controller.u5
  - robot.gripper_pose -> to_controller.u6
log:
  file: hil_robot.csv
  signals: [table.pose, table.velocity, human.force, sensor.wrench, robot.base_pose, robot.reach]
