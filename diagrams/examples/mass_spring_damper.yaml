# A mass on a spring and a damper, pushed by a unit step of force at t = 1 s:
# m x'' + c x' + k x = F(t). Its closed-form solution is checked in tests/test_simulator.cpp.
name: mass_spring_damper
rate: 1000                 # base rate, Hz
duration: 10               # simulated seconds
solver: {method: ode2}     # Heun at the base step: within 1e-4 of a tight CVODE (tools/compare-solvers)
parameters: {m: 2.0, k: 50.0, c: 1.0}
blocks:
  force: {type: step, time: 1.0, after: 1.0}
  accel: {type: sum, signs: "+--"}
  inv_m: {type: gain, k: 1/$m}
  v:     {type: integrator, x0: 0.0}
  x:     {type: integrator, x0: 0.0}
  spring: {type: gain, k: $k}
  damper: {type: gain, k: $c}
wires:
  - force.y -> accel.u1
  - spring.y -> accel.u2
  - damper.y -> accel.u3
  - accel.y -> inv_m.u
  - inv_m.y -> v.u
  - v.y -> x.u
  - x.y -> spring.u
  - v.y -> damper.u
log: {file: msd.csv, signals: [x.y, v.y]}
