# Figure 8 with WPRA role allocation: the shared wiring of figure8.yaml, condition 1.
extends: figure8.yaml
name: figure8_wpra
parameters: {condition: 1}
log:
  file: figure8_wpra.csv
  signals: [table.pose, table.velocity, plan.pose, plan.progress, human.force, sensor.wrench,
            estimator.human_y, role.expected, role.alpha, robot.base_pose, robot.reach]
