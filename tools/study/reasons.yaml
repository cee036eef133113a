# Why a statement of section 7.1 differs in the simulated study: statement id (see
# tools/study/statements.py) -> the reason found. tools/analyze-study shows a reason only in
# the row of a statement that differs. "Sample trials" are the logged runs of
# diagrams/figure8_{cra,wpra,dpra}.yaml (default human, seed 1) that tools/run-study writes to
# build/study/trials/; the numbers quoted were measured by hand on those logs with role.robot
# added to their log: signals (the robot's applied force; it is not logged by default).
ct_dpra_cra_order: >
  The two means are equal within noise (66.2 vs 66.0 s, Bonferroni p = 1.0); the paper's
  difference was not significant either, so its sign is not a finding a second sample must
  repeat. The simulated completion time is set by the human's own minimum-jerk timing
  (T = 15 L / 8 v per leg) in every condition; the robot can only speed it up where it leads
  (the human takes up a lead, it does not slow down for a lagging partner).
rf_cra_wpra: >
  Follows from WPRA's alpha not going to maximum effort (statement 30): alpha is in [0, 0.7)
  half of the time and at 0.5 or above only 38 % of it, so WPRA's share is close to CRA's
  (13.0 vs 12.5 N, Bonferroni p = 0.15), and CRA's measured robot wrench carries more braking
  (robot braking work in the sample trials: CRA 80 J, WPRA 16 J), which the mean |wrench|
  counts as effort.
wt_effect: >
  W_table is nearly a constant of the course: the table's friction over the same path
  (14 N x 16.4 m = 230 J in the sample trials) plus accelerating and braking it on each leg.
  The simulated dyad follows the course within 0.25 m in every condition
  (tests/test_figure8.cpp), so the condition means differ by about 1 % (300-304 J, the three
  sample trials 293-294 J) and the effect is within the trial-to-trial noise (p = 0.09). The
  paper's differences would need path or speed variations the model does not have.
wt_wpra_cra: >
  As for the effect of condition (statement 15): W_table is mostly friction over the same
  course, and WPRA's mean is the highest, not the lowest (304 vs CRA 300 J, about 1 %).
wt_wpra_dpra: >
  As for the effect of condition (statement 15): W_table is mostly friction over the same
  course (WPRA 304, DPRA 302 J).
wt_cra_dpra: >
  The ordering holds (CRA 300 < DPRA 302 J) but, as for the effect of condition
  (statement 15), W_table is mostly friction over the same course and the 1 % difference is
  not significant (Bonferroni p = 0.22).
w2_wpra_dpra_ns: >
  W2 integrates |u_2,m . x_2'|, braking as well as driving. Under DPRA alpha sits at -1 for a
  third of the level time, where the robot's measured wrench is its rendered damping
  -D_r x_2' against the motion; in the sample trials 147 of DPRA's 221 J of robot work are
  braking, against 16 of 186 J under WPRA. The ordering DPRA > WPRA holds (statement 24).
adi_cra_wpra_ns: >
  At each leg's start the robot's trapezoidal plan (0.05 m/s and 0.3 m/s^2 from the first
  instant) leads the human's minimum-jerk start (zero speed and acceleration), so the human
  brakes until it has taken up the lead. That start accounts for 84 of CRA's 135 and 123 of
  WPRA's 226 N s of disagreement in the sample trials (first 4 s of each leg's motion); under
  WPRA alpha is high when a leg starts (0.73-0.89 in the sample trial, after the end of the
  previous leg and the dwell), so the robot pushes harder into the human's brake than CRA's
  alpha = 0 does.
adi_dpra_cra: >
  The two are equal within their spread (DPRA 148 vs CRA 140 N s, Bonferroni p = 1.0; CRA's
  SE is 14 N s, sphericity violated; in the sample trials DPRA 128, CRA 135 N s). Most of
  either's disagreement is the leg-start mismatch common to all conditions (100 of DPRA's 128
  and 84 of CRA's 135 N s in the sample trials, first 4 s of each leg's motion). The paper's
  explanation (section 8: users facing an observable, discrete partner need fewer force
  oscillations to adapt) is not in the model: the simulated human adapts only to the table's
  motion, the same way in every condition, and has no notion of the robot's role.
fig18_wpra_max: >
  WPRA's alpha is knocked down at each leg start (from 0.73-0.89 to between -0.1 and 0.3
  within 4 s in the sample trial): the human's brake against the leading robot exceeds the
  10 N threshold (xi = 0 for 9.3 s of the sample WPRA trial, 5.8 s of it in the first 4 s of
  a leg's motion) and tau_- = -0.04 /(N s) weighs it twice tau_+; legs of 11-15 s then leave
  too little agreement time to reach alpha = 1 (38 % of the time at alpha >= 0.5, most
  frequent bin [0.6, 0.7)).
fig18_dpra_uniform: >
  Level 1 needs alpha^ above 0.6, 5 s at 0.2 /s from where level 0 begins (-0.4), without a
  disagreement beyond the threshold; each leg-start brake (xi = 0 for 5.5 s of the sample
  DPRA trial, 4.3 s of it in the first 4 s of a leg's motion) drops alpha^ at -2 /s, and in
  the sample trial every leg that starts at level 1 is at -1 four seconds later. So DPRA
  spends 53 % of its level time at 0 and 14 % at 1.
