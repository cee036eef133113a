# The paper's user study (section 5.3) in simulation: 18 simulated subjects x 3 conditions
# (CRA, WPRA, DPRA) x 3 trials = 162 runs of the Figure 8 loop. Conditions are presented in a
# balanced Latin square (6 sequences for 3 conditions, each used by 3 subjects); the trials of
# a condition follow each other, as in the paper. The simulated human does not learn: trials
# differ only in their noise and disagreement draws (each run has its own seed), so the order
# is recorded but has no effect.
#
# Per-subject human parameters are drawn from these distributions (see
# blocks/phri/simulated_human.cpp for what each does and where its range comes from):
# preferred speed around the plan's 0.5 m/s, reaction delay 0.1-0.25 s, force bandwidth
# around 3 Hz, arm stiffness and damping, force noise, how often the subject disagrees, and
# the time in which it takes up a lead of its partner (no measured value known: a factor of 2
# either side of the default 1 s). Conditions set nothing but the robot's role allocation:
# every subject is the same human in all three.
#
# The solver is figure8.yaml's, RK4 with two substeps: its metrics stay within 1e-4 of a tight
# CVODE reference (tools/compare-solvers), at about 1/35 of CVODE's cost at rtol 1e-6.
#
# Run: build/bin/tandem sweep diagrams/study.yaml --out study.csv   (or tools/run-study)
diagram: figure8.yaml
seed_parameter: human_seed
study:
  subjects: 18
  trials: 3
  seed: 2012
  conditions:
    CRA: {condition: 0}
    WPRA: {condition: 1}
    DPRA: {condition: 2}
  subject_parameters:
    human_speed: {normal: [0.5, 0.07], min: 0.3, max: 0.7}
    human_delay: {uniform: [0.1, 0.25]}
    human_bandwidth: {normal: [3.0, 0.7], min: 1.5, max: 5.0}
    human_noise: {normal: [1.5, 0.5], min: 0.3, max: 3.0}
    human_stiffness: {normal: [300.0, 80.0], min: 150.0, max: 500.0}
    human_damping: {normal: [80.0, 20.0], min: 40.0, max: 130.0}
    human_adaptation: {uniform: [0.5, 2.0]}
    human_disagreement_rate: {uniform: [0.02, 0.08]}
