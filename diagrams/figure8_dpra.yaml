# Figure 8 with DPRA role allocation: the shared wiring of figure8.yaml, condition 2.
extends: figure8.yaml
name: figure8_dpra
parameters: {condition: 2}
log:
  file: figure8_dpra.csv
  signals: [table.pose, table.velocity, plan.pose, plan.progress, human.force, sensor.wrench,
            estimator.human_y, role.expected, role.alpha, robot.base_pose, robot.reach]
