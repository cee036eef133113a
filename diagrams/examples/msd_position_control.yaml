# mass_spring_damper.yaml under position control, as a variant of it (extends:): the step of
# force goes, a proportional controller moves the mass to a target of 0.1 m, and the damper's
# velocity feedback also carries the controller's derivative gain (40 N s/m).
# Closed loop: 2 x'' + 41 x' + 500 x = 450 * 0.1, so x settles at 0.09 m.
extends: mass_spring_damper.yaml
name: msd_position_control
duration: 5
remove: [force]                  # the step of force, with its wire into accel.u1
blocks:
  target: {type: step, time: 1.0, after: 0.1}   # m
  error:  {type: sum, signs: "+-"}
  kp:     {type: gain, k: 450}                  # N/m
  damper: {k: $c + 40}           # a block of the extended diagram: only its k changes
wires:
  - target.y -> error.u1
  - x.y -> error.u2
  - error.y -> kp.u
  - kp.y -> accel.u1             # accel.u1 lost its driver with force
log: {file: msd_position_control.csv, signals: [target.y, x.y, v.y]}
