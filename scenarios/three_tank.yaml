kind: model_free
format_version: 1
name: three_tank
description: Section 4.1.3, the three-tank system identified online by the Kalman filter (4.9)-(4.17) and controlled by min-LS (4.28) and the predictive controller (4.40), Table 4.2 and Figs. 4.2-4.5
plant:                          # Table 4.1, (4.50)
  SA_m2: 0.0154
  Sn_m2: 5.0e-5
  h_max_m: 0.6
  Q_max_m3_s: 1.0e-4
  gamma1: 0.22
  gamma2: 0.28
  gamma3: 0.27
identification:                 # (4.5): all three levels, both pumps, two delays each: 3 x 11 = 33 weights
  r: 3
  m: 2
  ny: 2
  nu: 2
  alpha: 0.001                  # Q = alpha I (4.17)
  beta: 0.01                    # R = beta I
  P0: 1.0e10                    # P_0 = P0 I
  zeta0: 1                      # zeta_0 = 1
experiment:
  Ts_s: 1
  training_s: 5000              # (4.51)
  training_reading: every_second   # "t mod 333 is even" with t in whole seconds; blocks_of_333s: the other reading
  run_s: 1500                   # (4.52)-(4.53)
  samples: zero_to_end          # Table 4.2's means over t = 0 ... 1500 (N = 1501); after_each_step: the 1500 after each step
  pc_reference: current         # z_ref,k in the predictive controller's augmented state (4.36), as printed; next: z_ref,k+1
  controlled_outputs: [1, 2]    # z = (h1, h2)
  rank_tolerance: 4.4e-16       # min-LS: singular values below tol * s_max count as zero (4.26); the rank as defined, to machine precision (2 eps)
  free_run: {start_s: 600, span_s: 900}   # Fig. 4.4a: from 10 min for 15 min
predictive:                     # (4.29)-(4.42)
  Q_cont: 1                     # Q = I
  R_cont: 1                     # R = I
  solver: active_set            # the QP solved exactly (numerics/box_qp.hpp, soft_row_qp.hpp); the polytope row takes bleic
  tolerance: 1.0e-12
controllers:
  - {type: min-LS}
  - {type: PC, np: 10, nc: 9}
  - {type: PC, np: 20, nc: 19}
  - {type: PC, np: 30, nc: 29}
  - {type: PC, np: 40, nc: 39}
  - {type: PC, np: 50, nc: 49}
  - {type: PC, np: 60, nc: 59}
  - {type: PC, np: 70, nc: 69}
  - {type: PC, np: 80, nc: 79}
  - {type: PC, np: 90, nc: 89}
  - {type: PC, np: 60, nc: 59, constraint: {output: 3, max_m: 0.3, slack_weight: 0}}     # Fig. 4.5a (w = 0: no rows, the box QP)
  - {type: PC, np: 60, nc: 59, constraint: {output: 3, max_m: 0.3, slack_weight: 5}}     # Fig. 4.5b
  - {type: PC, np: 20, nc: 19, input_polytope: {a: [1, 1], b_m3_s: 1.5e-4}, solver: bleic}   # (4.35): q1 + q2 <= 1.5e-4 (each pump <= 1e-4)
  - {type: PC, np: 60, nc: 59, constraint: {output: 3, max_m: 0.3, slack_weight: 100}}   # Fig. 4.5c
thesis:
  # Each row names the parameters its values belong to: the hash of what that row depends on
  # (smcverify compare --json: controllers[].parameters_fnv1a); a row whose parameters differ is not compared.
  table_4_2:                    # mean u^2 [m^6/s^2], mean e^2 [m^2]
    min-LS: {mean_u2_m6_s2: 2.7332569e-9, mean_e2_m2: 0.0032333, parameters_fnv1a: "d19777241877a334"}
    PC np=10: {mean_u2_m6_s2: 2.7643026e-9, mean_e2_m2: 0.0032186, parameters_fnv1a: "fc30bbf4ad5ea7a4"}
    PC np=20: {mean_u2_m6_s2: 2.7650868e-9, mean_e2_m2: 0.0032099, parameters_fnv1a: "837e9a50e50efeae"}
    PC np=30: {mean_u2_m6_s2: 2.7655725e-9, mean_e2_m2: 0.0032064, parameters_fnv1a: "884c803436b14d6c"}
    PC np=40: {mean_u2_m6_s2: 2.7665269e-9, mean_e2_m2: 0.0032047, parameters_fnv1a: "46b0d78848cf7676"}
    PC np=50: {mean_u2_m6_s2: 2.7666369e-9, mean_e2_m2: 0.0032041, parameters_fnv1a: "fddbfb82d6fa0ba8"}
    PC np=60: {mean_u2_m6_s2: 2.7669043e-9, mean_e2_m2: 0.0032039, parameters_fnv1a: "4447e31c63e3e76e"}
    PC np=70: {mean_u2_m6_s2: 2.7672953e-9, mean_e2_m2: 0.0032039, parameters_fnv1a: "1dcd30fc07aca42c"}
    PC np=80: {mean_u2_m6_s2: 2.7743995e-9, mean_e2_m2: 0.0032062, parameters_fnv1a: "158da3842bd2d8b6"}
    PC np=90: {mean_u2_m6_s2: 2.7746371e-9, mean_e2_m2: 0.0032063, parameters_fnv1a: "5d70e8ba809688b0"}
