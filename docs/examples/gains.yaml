diagram: pid.yaml
grid:
  kp: [20, 40]
  ki: [0, 20]
