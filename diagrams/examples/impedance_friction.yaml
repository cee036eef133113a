# A 1 kHz sampled impedance controller (18 generic blocks) moving a mass that slides with Coulomb friction:
#   m v' = F_ctrl + F_push - Fc tanh(v / vs) - b v,   x' = v,
#   F_ctrl = K (x_d - x[k]) + D (v_d - v[k])   (sampled and held every 1 ms),
# with the reference x_d = A sin(2 pi f t), v_d = 2 pi f A cos(2 pi f t), and a push of 5 N
# from t = 4 s. The same equations are written by hand in tools/bench/impedance_friction_direct
# (the benchmark compares the two); tests/test_minor_steps.cpp checks them against each other.
name: impedance_friction
rate: 1000
duration: 10
solver: {method: ode2}     # Heun at the base step: within 1e-4 of a tight CVODE (tools/compare-solvers)
parameters:
  m: 1.5          # kg
  b: 2.0          # N s/m, viscous friction
  Fc: 3.0         # N, Coulomb friction
  vs: 0.01        # m/s, velocity scale of the tanh
  K: 400.0        # N/m, stiffness of the impedance
  D: 40.0         # N s/m, damping of the impedance
  A: 0.05         # m, amplitude of the reference
  f: 0.5          # Hz, frequency of the reference
blocks:
  # The reference, continuous, sampled with the measurements by the controller's holds.
  x_ref:     {type: sine, amplitude: $A, frequency: $f}
  v_ref:     {type: sine, amplitude: 2*pi*$f*$A, frequency: $f, phase: pi/2}
  x_des:     {type: zero_order_hold, period: 0.001}
  v_des:     {type: zero_order_hold, period: 0.001}
  x_meas:    {type: zero_order_hold, period: 0.001}
  v_meas:    {type: zero_order_hold, period: 0.001}
  pos_err:   {type: sum, signs: "+-"}
  vel_err:   {type: sum, signs: "+-"}
  stiffness: {type: gain, k: $K}
  damping:   {type: gain, k: $D}
  f_ctrl:    {type: sum, signs: "++"}
  # The plant.
  push:      {type: step, time: 4.0, after: 5.0}
  slip:      {type: gain, k: 1/$vs}
  slip_tanh: {type: math_function, function: tanh}
  coulomb:   {type: gain, k: $Fc}
  viscous:   {type: gain, k: $b}
  net:       {type: sum, signs: "++--"}
  inv_m:     {type: gain, k: 1/$m}
  v:         {type: integrator, x0: 0.0}
  x:         {type: integrator, x0: 0.0}
  # What is measured: the tracking error, continuous, read only by the metrics and the log.
  tracking_error: {type: sum, signs: "+-"}
wires:
  - x_ref.y -> x_des.u
  - v_ref.y -> v_des.u
  - x.y -> x_meas.u
  - v.y -> v_meas.u
  - x_des.y -> pos_err.u1
  - x_meas.y -> pos_err.u2
  - v_des.y -> vel_err.u1
  - v_meas.y -> vel_err.u2
  - pos_err.y -> stiffness.u
  - vel_err.y -> damping.u
  - stiffness.y -> f_ctrl.u1
  - damping.y -> f_ctrl.u2
  - f_ctrl.y -> net.u1
  - push.y -> net.u2
  - coulomb.y -> net.u3
  - viscous.y -> net.u4
  - net.y -> inv_m.u
  - inv_m.y -> v.u
  - v.y -> x.u
  - v.y -> slip.u
  - slip.y -> slip_tanh.u
  - slip_tanh.y -> coulomb.u
  - v.y -> viscous.u
  - x_ref.y -> tracking_error.u1
  - x.y -> tracking_error.u2
metrics:
  rms_error: {of: tracking_error.y, kind: rms, from: 1}
  max_error: {of: tracking_error.y, kind: max_abs, from: 1}
  final_x:   {of: x.y, kind: final}
log: {file: impedance_friction.csv, signals: [x.y, v.y, f_ctrl.y, tracking_error.y]}
