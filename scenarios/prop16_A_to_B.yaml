kind: constrained_smc
format_version: 1
name: prop16_A_to_B
description: Proposition 16, WP-A to WP-B from rest (Tables 5.1-5.3)
waypoints:                       # Table 5.2, Cartesian; joint angles come from inverse kinematics
  - {name: A, x_m: 0.900, y_m: 0.100}
  - {name: B, x_m: -0.700, y_m: 0.500}
robot: {fv: 0.2, fs: 0.4}        # Table 5.1
payload: {mass_kg: 0, pick_at: A}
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
initial: {q_halfwidth_deg: [0, 0], qdot_halfwidth_deg_s: [0, 0]}
simulation: {dt_s: 1.0e-4, integrator: euler, hold_s: 0.5, run_to_tf: true, max_segment_s: 120}
campaign: {payload_kg: [0, 100], fv: [0, 0.4], fs: [0, 0.8], q0_perturb_deg: 0.5, seed: 16}
thesis:                          # values printed in Proposition 16 and (5.169)-(5.179), for comparison
  parameters_fnv1a: "e25aef6deeabd466"   # the parameters these values belong to (smcverify bounds --json: thesis_reference)
  eta_dot_sup_rad_s2: 1.9368
  segments:
    - from: A
      to: B
      joints:
        - {sigma_r_M: 127, er_M_deg: 0.0122, er_M_star_deg: 1.2321, tau1_s: 21.86, tau2_s: 12.31, tf_s: 34.2, ydot_bound_deg_s: 1.7034}
        - {sigma_r_M: 11, er_M_deg: 0.0122, er_M_star_deg: 1.2321, tau1_s: 1.90, tau2_s: 12.31, tf_s: 14.3, ydot_bound_deg_s: 1.7034}
  joint_angles_deg: {A: [26.511, -51.318], B: [168.873, -62.720]}
