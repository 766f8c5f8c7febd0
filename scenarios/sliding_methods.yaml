kind: sliding_methods
format_version: 1
name: sliding_methods
description: Chapter 2, the textbook sliding-mode methods (unit vector, output feedback, boundary layer, integral SMC, MIMO relay, fast terminal SM, terminal chain, super-twisting), and Section 4.2's Algorithm 1 with m inputs, each with the bound its section promises checked on seeded random test systems
campaign:
  seed: 2114
  runs: 20                      # per method; smcverify report uses min(--runs, this)
terminal:                       # exponent ranges of the random terminal families, drawn per run
  ftsm_gamma: [0.5, 0.9]        # (2.138): inside (0, 1)
  chain_gamma0: [0.7, 0.95]     # (2.144), r = 3: inside (2/3, 1)
  chain_gamma1: [0.55, 0.95]    # (2.144), r = 3: inside (1/2, 1)
  chain_gamma_fraction: [0.1, 0.85]   # (2.144), r > 3: gamma_j = lo_j + f (1 - lo_j), lo_j = (r-j-1)/(r-j)
  chain_max_order: 4            # the chain (2.143) for r = 3, 4 (5 adds r = 5: 100 s more at 20 runs)
  eta: 1                        # both relay gains k = sup |Psi| + eta ((2.84) for (2.141))
  dt_s: 1.0e-5
super_twisting:                 # (2.132)-(2.134); the certificate (Moreno and Osorio 2012's quadratic form) is checked at load
  lambda: 6
  alpha: 4
  gamma_m: 0.8                  # Gamma constant, unknown in [gamma_m, gamma_M]
  gamma_M: 1.25
  psi_dot_M: 1.0                # |Psi'| <= psi_dot_M
  dt_s: 1.0e-5
linear:                         # the linear methods' designs: unit vector, integral tracking, boundary layer, integral SMC
  xi_M: 0.5                     # ||xi|| <= xi_M, the disturbance the gains are sized for (2.26), (2.57), (2.113)
  gamma: 0.2                    # k_s = ||SB|| xi_M + gamma (2.25)
  delta: 0.05                   # the boundary layer's width (2.119)
  dt_s: 2.0e-4
  f_M: 0.3                      # the unmatched disturbance bound ||f~_u|| <= f_M (2.63)-(2.66)
relay: {dt_s: 1.0e-5}           # the MIMO relay (2.89)-(2.97)
edwards_shtessel:               # (2.149)-(2.158); rho = rho_factor ||Psi'||_M / alpha
  eta: 0.2                      # (2.152)
  tau: 0.02                     # the filter's time constant (2.153)
  alpha: 0.7                    # (2.154), in (0, 1)
  eps: 0.2                      # (2.154)
  rho_factor: 3                 # (2.156)
  dt_s: 5.0e-5
  t_end_s: 10
robot_fast_terminal: {alpha: 2, beta: 1, gamma: 0.7, eta: 0.5, dt_s: 1.0e-4}   # (2.138), k = sup |Psi_j| + eta (2.141)
arbitrary_order:                # Levant (2003)'s r-sliding controllers (2.128), (2.131): the fitted order of accuracy
  psi_M: 1
  gamma_m: 1
  gamma_M: 2
  alpha: [2, 8, 20, 60]         # r = 1 ... 4, large enough
  taus: [0.008, 0.004, 0.002, 0.001, 0.0005]
  t_end_s: 20
  tolerance: 0.2                # |fitted - r| <= 0.2 r
multi_input_cm_smc:             # Section 4.2's Algorithm 1 with m inputs (4.59)-(4.64), Theorem 6 per channel
  channels: 3
  psi: 0.1
  kappa: 20                     # (4.66), per s
  u_max: 8                      # above v_M,i / m_m,i on the family (<= 1.5 / 0.35)
  Ts_s: 0.05                    # u* held over Ts (4.62)-(4.63)
