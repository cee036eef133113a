# Figure 8 with CRA role allocation: the shared wiring of figure8.yaml, condition 0.
extends: figure8.yaml
name: figure8_cra
parameters: {condition: 0}
log:
  file: figure8_cra.csv
  signals: [table.pose, table.velocity, plan.pose, plan.progress, human.force, sensor.wrench,
            estimator.human_y, role.expected, role.alpha, robot.base_pose, robot.reach]
