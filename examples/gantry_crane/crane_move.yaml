kind: gantry_crane
format_version: 1
name: crane_move
description: the trolley moved 1.5 m with its speed kept under 0.4 m/s, the load's mass unknown in [0.5, 4] kg
controller:                      # Algorithm 3 (Section 5.1.3) on y_r = p [m]
  algorithm: 3
  mu_r: 2
  mu_c: 3
  mu_alpha: 8
  beta: 1
  gamma: 0.8
  eps_r: 0.02
  eps_c: 0.02
  eta_dot_M: 0.5                 # > sup |l'| of the bound (5.169)
  eta_m: 0.12                    # < b_c - eps_c (5.37)
  Psi_M: 2                       # >= the certified sup |Psi| (smcverify bounds prints it)
  Gamma_m: 0.08                  # <= the certified inf Gamma
  Gamma_M: 0.12                  # >= the certified sup Gamma
  mu_e_fraction: 0.5
constraints: {a_c: 0.2, b_c: 0.15, c_c: 0.4}   # l(er) = min(a_c er^2 + b_c, c_c) [m/s] (5.151)
reference: {w: 1.5}
initial: {p: [-0.05, 0.05], v: [0, 0], theta: [-0.02, 0.02], omega: [0, 0]}
simulation: {dt: 1.0e-3, steps: 25000}        # 25 s > tf = 21.5 s (crane_smcverify bounds)
campaign: {seed: 3}
# The constrained phase: the trolley's start to its cruise at l = c_c (36 s on 2 threads; smcverify reach)
reach: {steps: 1500, cell_er: 2.0e-3, cell_ydot: 2.0e-3, split: 1, snap_every: 10, max_boxes: 200000}
