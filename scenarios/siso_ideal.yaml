kind: siso_csmc
format_version: 1
name: siso_ideal
description: the siso_constrained loop under Algorithm 2 (the ideal, discontinuous law)
controller:                      # Algorithm 2 (Section 5.1.3), else as siso_constrained.yaml
  algorithm: 2
  mu_r: 4
  mu_c: 6
  mu_alpha: 2
  beta: 1
  gamma: 0.8
  eps_r: 0.05
  eps_c: 0.05
  eta_dot_M: 2.8                 # > sup |l'| = 2 a_c c_c sqrt((c_c - b_c) / a_c) = 2.324 (5.169)
  eta_m: 0.4                     # < b_c - eps_c (5.37)
  Psi_M: 1
  Gamma_m: 0.8
  Gamma_M: 1.2
  mu_e_fraction: 0.5
constraints: {a_c: 0.6, b_c: 0.5, c_c: 1.5}   # l(er) = min(a_c er^2 + b_c, c_c) (5.151)
plant: {Psi_M: 1, Gamma_m: 0.8, Gamma_M: 1.2} # what the plant may do: every admissible Psi, Gamma (5.34)
initial: {er: [0.45, 0.5], ydot: [0, 0.05]}
simulation: {dt: 1.0e-3, steps: 8000, hold_steps: 100}   # 8 s > tf = 6.85 s (smcverify bounds)
campaign: {seed: 15}
falsify: {segments: 4}
reach:                           # most of the constrained phase: at ~0.77 s the enclosure, natural extension only where sgn switches, fails near er = 0.04
  steps: 750
  cell_er: 1.0e-3
  cell_ydot: 1.0e-2
  split: 1
  snap_every: 10
  max_boxes: 200000
