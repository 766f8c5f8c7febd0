kind: hrc_safety
format_version: 1
name: prop21_safety
description: Proposition 21, WP-A to WP-B with an obstacle entering the safety disk and the stop zone (Tables 5.4-5.5, Fig. 5.11)
waypoints:                       # Table 5.4; WP-B on the q2 >= 0 branch (w2 = +92.388 deg)
  - {name: A, x_m: 0.900, y_m: 0.100}
  - {name: B, x_m: -0.700, y_m: -0.100, q2_branch: positive}
robot: {fv: 0.2, fs: 0.4}        # Table 5.1
payload: {mass_kg: 80, pick_at: A}   # Fy = 9.81 * 80 N, active all along (Section 5.2.2)
controller:                      # Table 5.5, both joints; mu_e = eta_m sqrt2 / 50 (Prop. 21)
  mu_r: 10
  mu_c: 10
  mu_alpha: 25
  beta: 5
  gamma: 0.7
  eps_r: 0.001
  eps_c: 0.001
  eta_dot_M: 0.16
  eta_m: 0.17
  Psi_M: 10
  Gamma_m: 1
  Gamma_M: 1
  mu_e_fraction: 0.02
initial: {q_halfwidth_deg: [0, 0], qdot_halfwidth_deg_s: [0, 0]}   # at WP-A, at rest
simulation: {dt_s: 5.0e-5, integrator: euler, hold_s: 0.5}
safety:
  contour_graph: {l_high_deg_s: 30, l_low_deg_s: 10, m: 0.15}   # Section 5.2.2
  b_m: 1.75
  max_time_s: 60
  negative_control_b_m: 0.4      # the report's undersized zone, below (5.228) and below r_o
  obstacle:
    radius_m: 0.5
    v_max_m_s: 1.0
    start_m: [-0.5, 5.0]         # outer zone
    path:                        # like Fig. 5.11: into D, into S, stay > 1 s, leave D for good
      - {x_m: -0.3, y_m: 2.0, speed_m_s: 1.0, dwell_s: 1.5}
      - {x_m: -3.2, y_m: 4.2, speed_m_s: 1.0}
campaign: {payload_kg: [0, 100], fv: [0, 0.4], fs: [0, 0.8], seed: 21}
thesis:                          # values printed in Section 5.2.2 and Proposition 21
  parameters_fnv1a: "abe745920a8fba5c"   # the parameters these values belong to (smcverify bounds --json: thesis_reference)
  eta_dot_bound: 0.1500          # (5.266): m v_oc,M
  eta_low: 0.1735                # (5.267): l_low - eps_c
  qdot_M_deg_s: 0.424            # (5.268); the statement rounds to 0.43
  v_collision_bound_m_s: 0.0104  # (5.269); the statement rounds to 0.011
  tau_s: 0.9944                  # (5.270)
  b_required_m: 1.7374           # (5.271)
  b_m: 1.75
  er_M_deg: 0.0024               # (5.272)
  joint_angles_deg: {A: [26.511, -51.318], B: [153.714, 92.388]}
