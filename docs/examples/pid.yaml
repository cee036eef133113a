name: pid_mass
duration: 10
solver: {method: arkode-erk, order: 4}
parameters:
  m: 2.0            # kg
  d: 1.0            # N s/m
  kp: 40            # N/m
  ki: 20            # N/(m s)
  kd: 2*sqrt($kp*$m) - $d   # N s/m: critical damping of m x'' + (d + kd) x' + kp x
blocks:
  ref:   {type: step, time: 0.1, after: 1.0}
  err:   {type: sum, signs: "+-"}
  p:     {type: gain, k: $kp}
  i_err: {type: integrator}
  i:     {type: gain, k: $ki}
  v_fb:  {type: gain, k: $kd + $d}
  force: {type: sum, signs: "++-"}
  accel: {type: gain, k: 1/$m}
  v:     {type: integrator}
  x:     {type: integrator}
wires:
  - ref.y -> err.u1
  - x.y -> err.u2
  - err.y -> p.u
  - err.y -> i_err.u
  - i_err.y -> i.u
  - p.y -> force.u1
  - i.y -> force.u2
  - v.y -> v_fb.u
  - v_fb.y -> force.u3
  - force.y -> accel.u
  - accel.y -> v.u
  - v.y -> x.u
metrics:
  overshoot: {of: x.y, kind: overshoot, target: 1.0, from: 0.1}
  settling:  {of: x.y, kind: settling_time, target: 1.0, band: 0.02, from: 0.1}
  iae:       {of: err.y, kind: integral_abs, from: 0.1}
log: {signals: [x.y, err.y]}
