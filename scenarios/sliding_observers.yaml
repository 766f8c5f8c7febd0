kind: sliding_observers
format_version: 1
name: sliding_observers
description: Chapter 2, Section 2.2, the sliding-mode observers (Utkin, Walcott-Zak, Edwards-Spurgeon with fault reconstruction, Barbot's triangular observer) and Levant's differentiator, each with its convergence checked on seeded random test systems and a named example, the differentiator's accuracy exponents fitted against the theory
campaign:
  seed: 2202
  runs: 12                      # per observer; smcverify report uses min(--runs, this)
differentiator:                 # Levant (2003)'s differentiator, orders 1..5, on multi-sines with |f^(n+1)| <= L
  L: 1                          # (2.184)
  t_end_s: 20
  taus: [0.02, 0.01, 0.005, 0.0025]       # sampling steps of the tau exponent (no noise; smaller ones reach round-off at n = 5)
  noises: [1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4] # noise bounds of the eps exponent, sampled at noise_tau
  noise_tau: 0.0001
  exponent_tolerance: 0.25      # |fitted - theory| allowed per fitted exponent
