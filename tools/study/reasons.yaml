# Why a statement of section 7.1 differs in the simulated study: statement id (see
# tools/study/statements.py) -> the reason found. tools/analyze-study shows a reason only in
# the row of a statement that differs. "Sample trials" are the logged runs of
# diagrams/figure8_{cra,wpra,dpra}.yaml (default human, seed 1) that tools/run-study writes to
# build/study/trials/; the numbers quoted were measured by hand on those logs with role.robot
# added to their log: signals (the robot's applied force; it is not logged by default).
ct_dpra_cra_order: >
  The two means are equal within noise (66.2 vs 65.9 s, Bonferroni p = 1.0); the paper's
  difference was not significant either, so its sign is not a finding a second sample must
  repeat. The simulated completion time is set by the human's own minimum-jerk timing
  (T = 15 L / 8 v per leg) in every condition; the robot can only speed it up where it leads
  (the human takes up a lead, it does not slow down for a lagging partner).
rf_cra_wpra: >
  Follows from WPRA's alpha not going to maximum effort (statement 30): with alpha mostly in
  (0, 0.7) WPRA's share is close to CRA's, and CRA's measured robot wrench carries more
  braking (robot braking work in the sample trials: CRA 97 J, WPRA 27 J), which the mean
  |wrench| counts as effort.
wt_wpra_cra: >
  W_table is nearly a constant of the course: the table's friction over the same path
  (14 N x 16.3 m = 228 J) plus accelerating and braking it on each leg; the simulated dyad
  follows the course within 0.25 m in every condition (tests/test_figure8.cpp), so the
  conditions differ by about 1 % (298-302 J). The paper's differences would need path or
  speed variations the model does not have.
wt_wpra_dpra: >
  As for WPRA < CRA: W_table is mostly friction over the same course (302 J in both, about
  1 % above CRA).
w2_wpra_dpra_ns: >
  W2 integrates |u_2,m . x_2'|, braking as well as driving. Under DPRA alpha sits at -1 for a
  third of the level time, where the robot's measured wrench is its rendered damping
  -D_r x_2' against the motion; in the sample trials 196 of DPRA's 262 J of robot work are
  braking, against 27 of 166 J under WPRA. The ordering DPRA > WPRA holds (statement 24).
adi_cra_wpra_ns: >
  At each leg's start the robot's trapezoidal plan (0.05 m/s and 0.3 m/s^2 from the first
  instant) leads the human's minimum-jerk start (zero speed and acceleration), so the human
  brakes until it has taken up the lead. That start accounts for 96 of CRA's 164 and 129 of
  WPRA's 225 N s of disagreement in the sample trials (first 4 s of each leg's motion); under
  WPRA alpha is high when a leg starts (0.74-0.88 in the sample trial, after the end of the
  previous leg and the dwell), so the robot pushes harder into the human's brake than CRA's
  alpha = 0 does.
adi_dpra_cra: >
  DPRA's mean is the lowest (151 vs 169 N s) but not significantly below CRA's, whose spread
  is large (SE 18 N s, sphericity violated). Most of DPRA's disagreement is the leg-start
  mismatch common to all conditions (98 of 123 N s in the sample trial). The paper's
  explanation (section 8: users facing an observable, discrete partner need fewer force
  oscillations to adapt) is not in the model: the simulated human adapts only to the table's
  motion, the same way in every condition, and has no notion of the robot's role.
fig18_wpra_max: >
  WPRA's alpha is knocked down at each leg start (from 0.74-0.88 to about 0 within 4 s in
  the sample trial): the human's brake against the leading robot exceeds the 10 N threshold (xi = 0 for 10.6 s of the sample WPRA trial, 6.5 s of it
  in the first 4 s of a leg's motion) and tau_- = -0.04 /(N s) weighs it twice tau_+; legs
  of 11-15 s then leave too little agreement time to reach alpha = 1 (35 % of the time at
  alpha >= 0.5, most frequent bin [0.6, 0.7)).
fig18_dpra_uniform: >
  Level 1 needs alpha^ above 0.6, 5 s at 0.2 /s from where level 0 begins (-0.4), without a
  disagreement beyond the threshold; each leg-start brake (xi = 0 for 6.4 s of the sample
  DPRA trial, 4.7 s of it in the first 4 s of a leg's motion) drops alpha^ at -2 /s, and in
  the sample trial every leg that starts at level 1 is at -1 four seconds later. So DPRA
  spends 53 % of its level time at 0 and 12 % at 1.
