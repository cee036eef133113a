# Figure 7(b) of the paper: the discrete proactive role allocation (DPRA, section 3.4.3) driven
# by the same scripted human force along y^C as figure7_wpra.yaml, expected direction positive.
# The internal alpha^ rises at tau+ = 0.2 /s while the human agrees or is silent (a force
# below the 10 N threshold is silent) and falls at tau- = -2 /s while they disagree; a
# quantiser with hysteresis (band 0.2 around +-0.5) maps it to a level in {-1, 0, 1}, and
# alpha ramps to the level at tau_b = 2 /s. Levels: -1, 0 from 3 s, 1 from 8 s, back to 0 and
# -1 early in the disagreement (beyond 10 N from 8.75 s to 11.25 s), 0 from 14.25 s, 1 from
# 19.25 s.
#   0-1 s silence, 1-5.5 s agreement (15 N), 5.5-8.5 s silence, 8.5-11.5 s disagreement
#   (-20 N), 11.5-13 s silence, 13-19 s agreement (15 N), 19-20 s silence.
name: figure7_dpra
rate: 1000                 # base rate, Hz
duration: 20               # simulated seconds
blocks:
  human:                   # estimated human force along y^C, N
    type: piecewise_linear
    times:  [0, 1, 1.5, 5, 5.5, 8.5, 9, 11, 11.5, 12.5, 13, 18.5, 19, 20]
    values: [0, 0, 15, 15, 0, 0, -20, -20, 0, 0, 15, 15, 0, 0]
  expected: {type: constant, value: 1}   # the expected direction: positive
  role:
    type: role_discrete
    tau_plus: 0.2
    tau_minus: -2
    tau_blend: 2
    threshold: 10
    hysteresis: 0.2
    alpha0: -1
wires:
  - human.y -> role.human
  - expected.y -> role.expected
log: {file: figure7_dpra.csv, signals: [human.y, role.alpha, role.level, role.internal]}
