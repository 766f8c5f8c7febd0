kind: constrained_smc
format_version: 1
name: prop17_B_to_C
description: Proposition 17, WP-B to WP-C from the box (5.180)-(5.181)
waypoints:                       # Table 5.2, Cartesian; joint angles come from inverse kinematics
  - {name: B, x_m: -0.700, y_m: 0.500}
  - {name: C, x_m: 0.100, y_m: 0.400}
robot: {fv: 0.2, fs: 0.4}        # Table 5.1
payload: {mass_kg: 80, pick_at: B}
constraints: {a_c: 0.6, b_c_deg_s: 10, c_c_deg_s: 70}   # (5.151)
controller:                      # Table 5.3, both joints; mu_e = eta_m sqrt2 / 100 (Prop. 16)
  mu_r: 75
  mu_c: 75
  mu_alpha: 35
  beta: 5
  gamma: 0.8
  eps_r: 0.007
  eps_c: 0.007
  eta_dot_M: 1.94
  eta_m: 0.166
  Psi_M: 10
  Gamma_m: 1
  Gamma_M: 1
  mu_e_fraction: 0.01
initial: {q_halfwidth_deg: [0.0122, 0.0122], qdot_halfwidth_deg_s: [1.71, 1.71]}   # (5.180)-(5.181)
simulation: {dt_s: 1.0e-4, integrator: euler, hold_s: 0.5, run_to_tf: true, max_segment_s: 120}
campaign: {payload_kg: [0, 100], fv: [0, 0.4], fs: [0, 0.8], q0_perturb_deg: 0.5, seed: 17}
thesis:                          # values printed in Proposition 17 and (5.182)-(5.192), for comparison
  parameters_fnv1a: "edff04edfed4070c"   # the parameters these values belong to (smcverify bounds --json: thesis_reference)
  segments:
    - from: B
      to: C
      joints:
        - {sigma_r_M: 47, er_M_deg: 0.0122, tau1_s: 8.1, tau2_s: 12.4, tf_s: 20.5, ydot_bound_deg_s: 1.7034}
        - {sigma_r_M: 67, er_M_deg: 0.0122, tau1_s: 11.6, tau2_s: 12.4, tf_s: 24.0, ydot_bound_deg_s: 1.7034}
  initial_q2_center_deg: -62.750   # (5.180) centres q2 at -62.750 deg, Table 5.2 gives -62.720 deg
  joint_angles_deg: {B: [168.873, -62.720], C: [117.562, -136.817]}
