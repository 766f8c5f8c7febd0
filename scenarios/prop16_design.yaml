kind: constrained_smc
format_version: 1
name: prop16_design
description: Proposition 16's move A -> B with a torque limit, the starting point of smcverify design (not a thesis example)
waypoints:                       # Table 5.2, as prop16_A_to_B.yaml
  - {name: A, x_m: 0.900, y_m: 0.100}
  - {name: B, x_m: -0.700, y_m: 0.500}
# Table 5.1's friction and a torque limit the thesis does not state: its gains ask for about 8040 N m
# at the first step (smcverify simulate scenarios/prop16_A_to_B.yaml --json -: max_abs_tau_Nm).
robot: {fv: 0.2, fs: 0.4, tau_max_Nm: [5000, 5000]}
payload: {mass_kg: 0, pick_at: A}
constraints: {a_c: 0.6, b_c_deg_s: 10, c_c_deg_s: 70}   # (5.151)
controller:                      # Table 5.3, the search's centre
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
