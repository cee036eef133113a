# Figure 7(a) of the paper: the weighted proactive role allocation (WPRA, eq. 18-19) driven by
# a scripted human force along y^C, with the expected direction positive. From alpha0 = -1
# (minimum robot effort) alpha rises during silence (|u| < 10 N: at tau+ * 10 N = 0.2 /s) and
# agreement (at tau+ |u|), saturates at 1, falls fast during the disagreement (at tau- |u|)
# down to -1, and rises again when the human agrees again. Same profile as figure7_dpra.yaml.
#   0-1 s silence, 1-5.5 s agreement (15 N), 5.5-8.5 s silence, 8.5-11.5 s disagreement
#   (-20 N), 11.5-13 s silence, 13-19 s agreement (15 N), 19-20 s silence.
name: figure7_wpra
rate: 1000                 # base rate, Hz
duration: 20               # simulated seconds
blocks:
  human:                   # estimated human force along y^C, N
    type: piecewise_linear
    times:  [0, 1, 1.5, 5, 5.5, 8.5, 9, 11, 11.5, 12.5, 13, 18.5, 19, 20]
    values: [0, 0, 15, 15, 0, 0, -20, -20, 0, 0, 15, 15, 0, 0]
  expected: {type: constant, value: 1}   # the expected direction: positive
  role: {type: role_weighted, tau_plus: 0.02, tau_minus: -0.04, threshold: 10, alpha0: -1}
wires:
  - human.y -> role.human
  - expected.y -> role.expected
log: {file: figure7_wpra.csv, signals: [human.y, role.alpha]}
