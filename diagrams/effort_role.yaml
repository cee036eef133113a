# The effort-role behaviour of Figure 8 (its grey box) as one subsystem: role allocation,
# sharing policy (eq. 17) and sharing strategy (eq. 9, 11, 12, 15). `condition` picks the role
# allocation: 0 CRA (alpha = 0), 1 WPRA (eq. 18-19), 2 DPRA (section 3.4.3), with the numbers
# of section 5.2 as its parameters. Used by figure8.yaml as block `role`:
# `--set role.tau_plus=0.05` changes WPRA's tau_+ (a parameter of the subsystem),
# `--set role.dpra.hysteresis=0.3` a block inside it.
name: effort_role
parameters:
  condition: 1
  grasp_human: [0.0, 0.9]
  grasp_robot: [0.0, -0.9]
  tau_plus: 0.02          # WPRA tau_+,w, 1/(N s)
  tau_minus: -0.04        # WPRA tau_-,w, 1/(N s)
  threshold: 10.0         # silent-agreement threshold of WPRA (section 5.2) and DPRA, N
  dpra_tau_plus: 0.2      # DPRA tau_+,d, 1/s
  dpra_tau_minus: -2.0    # DPRA tau_-,d, 1/s
  tau_blend: 2.0          # DPRA tau_b, 1/s
  alpha0: -1.0            # initial alpha of WPRA and DPRA
blocks:
  cra: {type: role_constant, alpha: 0.0}
  wpra: {type: role_weighted, tau_plus: $tau_plus, tau_minus: $tau_minus, threshold: $threshold,
         alpha0: $alpha0}
  dpra: {type: role_discrete, tau_plus: $dpra_tau_plus, tau_minus: $dpra_tau_minus,
         tau_blend: $tau_blend, threshold: $threshold, alpha0: $alpha0}
  allocation: {type: multiport_switch, inputs: 3, index: $condition}
  sharing: {type: effort_sharing, grasp_human: $grasp_human, grasp_robot: $grasp_robot,
            period: 0.001}
inputs:
  wrench: sharing.wrench                     # desired external wrench u_c (eq. 23)
  pose: sharing.pose                         # table pose
  human: [cra.human, wpra.human, dpra.human] # estimated human force along y^C (eq. 20)
outputs:
  robot: sharing.robot                       # robot's applied force, to the admittance
  alpha: allocation.y                        # policy parameter
  expected: sharing.expected                 # human's balanced share along y^C
wires:
  - sharing.expected -> cra.expected
  - sharing.expected -> wpra.expected
  - sharing.expected -> dpra.expected
  - cra.alpha -> allocation.u1
  - wpra.alpha -> allocation.u2
  - dpra.alpha -> allocation.u3
  - allocation.y -> sharing.alpha
