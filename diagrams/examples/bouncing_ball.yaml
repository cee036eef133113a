# A ball dropped from h0 onto the floor, bouncing back with e times its impact speed: h'' = -g,
# and at each impact (h falling through 0) v := -e v. Built from two integrators, the velocity's
# reset by the height; each impact is an event located inside the 1 ms step, so the impact
# times follow the closed form t1 = sqrt(2 h0 / g), t(k+1) = t(k) + 2 e^k t1 to rounding
# (tests/test_events.cpp). The bounces pile up at t1 (1 + 2e / (1 - e)) = 2.56 s (a Zeno
# point): run it past that and it stops there as chattering, naming the block and the time.
name: bouncing_ball
rate: 1000                 # base rate, Hz
duration: 2                # s
solver: {method: ode2}     # exact for a parabola: the impacts are where the closed form says
parameters:
  h0: 1                    # drop height, m
  e: 0.7                   # coefficient of restitution
  g: 9.81                  # m/s^2
blocks:
  gravity: {type: constant, value: -$g}
  v:       {type: integrator, x0: 0, reset: falling}   # reset when the height falls through 0
  h:       {type: integrator, x0: $h0, lower: 0}          # the floor
  rebound: {type: gain, k: -$e}                         # the velocity after the impact
  impact:  {type: hit_crossing, direction: falling, keep: 3}
wires:
  - gravity.y -> v.u
  - v.y -> h.u
  - h.y -> v.reset
  - v.y -> rebound.u
  - rebound.y -> v.x_reset
  - h.y -> impact.u
metrics:
  bounce1: {of: "impact.times[0]", kind: final}    # s
  bounce2: {of: "impact.times[1]", kind: final}
  bounce3: {of: "impact.times[2]", kind: final}
log: {file: bouncing_ball.csv, signals: [h.y, v.y, impact.y]}
