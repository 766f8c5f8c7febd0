kind: cstr_filters
format_version: 1
name: cstr_filters
description: Section 3.5, CSTR state estimation, EKF / SVSF / combined filter (CA) tuned on five training models and tested on the real plant
noise:                          # (3.104)
  sigma_CA_mol_l: 0.8e-3
  sigma_T_K: 0.5
  alt_sigma_CA_mol_l: 0.8       # the reading under which Table 3.4's Meas. column is reproduced (report)
training:                       # (3.95), (3.112)
  models: 5
  variation_percent: 20
  span_min: 60
  seed: 35
budget:                         # evaluations per training model, about Table 3.2's counts
  EKF: 3700
  SVSF: 4400
  RF: 1500                      # the reformulated SVSF, the start of the CA search (Theorem 5)
  CA: 9600
  report: 300                   # per filter and model in `smcverify report`
test:                           # Section 3.5.2
  inputs_K: [5, -5]
  span_min: 6
  realizations: 100
  seed: 36
evaluate:                       # the thesis's tuned parameters (Table A.1, Table 3.3), run through the same test
  - {name: thesis I, filter: EKF, q11: 0.4857705, q12: -0.0001, q22: 0.0112983}
  - {name: thesis I, filter: SVSF, phi1: 0.9999891, phi2: 0.9999389, psi1: 4.0112549, psi2: 6.4780212}
  - {name: thesis I, filter: CA, alpha_bar: 0.19405, beta_bar: 0.000121, iota_bar: 0.999999, eta: 0.406164, zeta: 0.782612, psi1: 782730, psi2: 338831, N: 293}
  - {name: thesis II, filter: EKF, q11: 0.489697, q12: 3.47e-05, q22: 777.6116}
  - {name: thesis II, filter: SVSF, phi1: 0.9999695, phi2: 0.7109375, psi1: 4.0348145, psi2: 6.1078125}
  - {name: thesis II, filter: CA, alpha_bar: 0.2678, beta_bar: 6.3e-05, iota_bar: 0.999996, eta: 0.070489, zeta: 0.99833, psi1: 344703, psi2: 564855, N: 356}
  - {name: thesis III, filter: EKF, q11: 18.365799, q12: 3.6e-05, q22: 143.88359}
  - {name: thesis III, filter: SVSF, phi1: 0, phi2: 0.0002407, psi1: 0.0635671, psi2: 1.2476379}
  - {name: thesis III, filter: CA, alpha_bar: 0.008947, beta_bar: 4.6e-05, iota_bar: 0.999996, eta: 0.147509, zeta: 0.915384, psi1: 361599, psi2: 86378, N: 5}
  - {name: thesis IV, filter: EKF, q11: 0.1054488, q12: 4.6e-05, q22: 369.08842}
  - {name: thesis IV, filter: SVSF, phi1: 0.9999843, phi2: 0.9999542, psi1: 6.0151829, psi2: 3.2376635}
  - {name: thesis IV, filter: CA, alpha_bar: 0.279587, beta_bar: 0.026638, iota_bar: 0.970876, eta: 0.047929, zeta: 0.603115, psi1: 528841, psi2: 370922, N: 353}
  - {name: thesis V, filter: EKF, q11: 18.410656, q12: 4.72e-05, q22: 246.7596}
  - {name: thesis V, filter: SVSF, phi1: 0, phi2: 0, psi1: 0.0635484, psi2: 1.2476431}
  - {name: thesis V, filter: CA, alpha_bar: 0.008947, beta_bar: 4.6e-05, iota_bar: 0.999996, eta: 0.147509, zeta: 0.915384, psi1: 361599, psi2: 86378, N: 5}
thesis:
  parameters_fnv1a: "f9109d2687986747"   # the parameters these values belong to (smcverify tune --json: thesis_reference)
  table_3_2:                    # J(P*), iterations, minutes, per training model
    EKF: {J: [0.3755, 0.5908, 0.8531, 0.4280, 0.8534], evaluations: [4189, 2873, 3907, 3296, 4001], minutes: [3.59, 2.59, 3.28, 2.87, 3.45]}
    SVSF: {J: [0.4951, 0.5139, 0.8538, 0.3167, 0.8538], evaluations: [4800, 5223, 3672, 4753, 3578], minutes: [2.38, 2.67, 1.74, 2.40, 1.78]}
    CA: {J: [0.3697, 0.3659, 0.5751, 0.2018, 0.5751], evaluations: [7074, 11045, 9093, 11542, 9093], minutes: [215.18, 410.51, 34.70, 414.53, 34.36]}
  table_3_3:                    # CA parameters per training model
    alpha_bar: [0.194050, 0.267800, 0.008947, 0.279587, 0.008947]
    beta_bar: [0.000121, 0.000063, 0.000046, 0.026638, 0.000046]
    iota_bar: [0.999999, 0.999996, 0.999996, 0.970876, 0.999996]
    eta: [0.406164, 0.070489, 0.147509, 0.047929, 0.147509]
    zeta: [0.782612, 0.998330, 0.915384, 0.603115, 0.915384]
    psi1: [782730, 344703, 361599, 528841, 361599]
    psi2: [338831, 564855, 86378, 370922, 86378]
    N: [293, 356, 5, 353, 5]
  table_a_1:
    EKF: {q11: [0.4857705, 0.4896970, 18.365799, 0.1054488, 18.410656], q12: [-0.000100, 0.0000347, 0.0000360, 0.0000460, 0.0000472], q22: [0.0112983, 777.61160, 143.88359, 369.08842, 246.75960]}
    SVSF: {psi1: [4.0112549, 4.0348145, 0.0635671, 6.0151829, 0.0635484], psi2: [6.4780212, 6.1078125, 1.2476379, 3.2376635, 1.2476431], phi1: [0.9999891, 0.9999695, 0, 0.9999843, 0], phi2: [0.9999389, 0.7109375, 0.0002407, 0.9999542, 0]}
  table_3_4:                    # c_error mean per input, filter, training model; Meas. per input
    "5":
      EKF: [0.2867, 0.5086, 0.8475, 0.3997, 0.8480]
      SVSF: [0.2738, 0.2715, 0.8090, 0.2361, 0.8090]
      CA: [0.1995, 0.1978, 0.1963, 0.1844, 0.1963]
      Meas: 0.8887
    "-5":
      EKF: [0.2834, 0.5079, 0.8512, 0.3788, 0.8516]
      SVSF: [0.2566, 0.2540, 0.8121, 0.1980, 0.8120]
      CA: [0.1187, 0.1210, 0.1094, 0.1054, 0.1094]
      Meas: 0.8925
