kind: sliding_observers
format_version: 1
name: sliding_observers
description: Chapter 2, Section 2.2, the sliding-mode observers (Utkin, Walcott-Zak, Edwards-Spurgeon with fault reconstruction, Barbot's triangular observer) and Levant's differentiator, each with its convergence checked on seeded random test systems and a named example, the differentiator's accuracy exponents fitted against the theory
campaign:
  seed: 2202
  runs: 12                      # per observer; smcverify report uses min(--runs, this)
system:                         # run 0 of every linear-observer check and simulate's example: x' = A x + B u + M xi, y = C x
  name: DC motor                # Control Tutorials for MATLAB and Simulink: J = 0.01, b = 0.1, K = 0.01, R = 1, L = 0.5; x = (angle, speed, current)
  A: [[0, 1, 0], [0, -10, 1], [0, -0.02, -2]]
  B: [[0], [0], [2]]            # armature voltage
  C: [[1, 0, 0], [0, 0, 1]]     # angle and current measured
  M: [[0], [0], [2]]            # an actuator fault (a load torque, M = (0, 1, 0), fails (2.173): C M = 0)
observers: [utkin, walcott_zak, edwards_spurgeon]   # each one's existence conditions checked at load
designs:                        # the observers: the named system's (existence checked at load) and xi_M, the two eta for every campaign run
  xi_M: 0.5                     # |xi_i| <= xi_M, which Walcott-Zak and Edwards-Spurgeon assume; the example's amplitude
  utkin_pole: -3                # every eigenvalue of A11 + L A21 (2.161)-(2.162)
  utkin_rho_factor: 3           # rho over the gain that keeps |(A21 e1)_i| < rho for the initial error (2.162)
  walcott_zak_eta: 0.2          # rho = xi_M + eta (2.168)
  edwards_spurgeon_poles: [-2, -3]   # A_s22's eigenvalues, spread from first to last (2.177)
  edwards_spurgeon_eta: 0.2     # (2.179)
differentiator:                 # Levant (2003)'s differentiator on multi-sines with |f^(n+1)| <= L
  orders: [1, 2, 3, 4, 5]       # n, each in 1..5
  L: 1                          # (2.184)
  lambda: [1.1, 1.5, 2, 3, 5, 8]   # lambda_0..lambda_5 of (2.185)-(2.188): Levant (2003)
  t_end_s: 20
  taus: [0.02, 0.01, 0.005, 0.0025]       # sampling steps of the tau exponent (no noise; smaller ones reach round-off at n = 5)
  noises: [1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4] # noise bounds of the eps exponent, sampled at noise_tau
  noise_tau: 0.0001
  exponent_tolerance: 0.25      # |fitted - theory| allowed per fitted exponent, relative below 1: 0.25 x min(1, exponent)
