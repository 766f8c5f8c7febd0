kind: cm_smc
format_version: 1
name: cstr_cm_smc
description: Section 4.2.3, the CSTR tracking (4.94) with the chattering-mitigated SMC (Algorithm 1), the adaptive SMC of Plestan et al. (Appendix C), Huang's adaptation without reset and the predictive controller on the online-identified model, Table 4.3 and Theorem 6
plant:
  parameters: nominal           # Table 3.1
  x0: [0.875, 325]              # CA(t0) [mol/l], T(t0) [K]
identification:                 # (4.5): both outputs, one input, ny = 3, nu = 2: 2 x 9 = 18 weights
  ny: 3
  nu: 2
  alpha: 0.01
  beta: 0.001
  P0: 1.0e10
  zeta0: 1
units:                          # what the controllers see; the plant runs in mol/l and minutes
  concentration: mol/m3         # the reading that explains Table 4.3's scale (mol/l: the literal one, in the report)
  time: s
predictive:                     # (4.29)-(4.42)
  np: 20
  nc: 19
  Q_cont: 1
  R_cont: 0.001
  u_max_K: 50                   # |Delta Tc| <= 50 K, every controller's input limit
  solver: bleic
  tolerance: 1.0e-10
  reference: current            # z_ref,k in the augmented state (4.36), as printed; next: z_ref,k+1
cm_smc: {psi: 0.5, p: 1, xi: 10, kappa: 10, k0: 20}            # (4.89)
a_smc: {eps1: 1, k1bar: 10, k3bar: 2, tau1: 100, k0: 20, gamma0: 0}   # Appendix C
huang: {kappa: 10, k0: 20}      # (4.66) with Algorithm 1's kappa and k(t0), never reset
sliding:
  lambda: 0.05                  # (4.82), per the controllers' time unit
timing:
  Ts_s: 1
  substeps: 100                 # the SMC's fine step h = Ts / 100 = 10 ms, RK4 for the plant
  training_min: 20              # (4.95)
  run_min: 15
training:                       # (4.95): omega and A drawn per segment (the thesis says they "vary")
  segment_s: 100
  period_range_s: [50, 3000]    # omega in [2 pi / 3000, 2 pi / 50] rad/s
  amplitude_range_K: [0.5, 2.5]
  seed: 41
references:                     # (4.94)
  - {until_min: 4, value_mol_l: 0.80}
  - {until_min: 8, value_mol_l: 0.75}
  - {until_min: 12, value_mol_l: 0.70}
  - {until_min: 15, value_mol_l: 0.85}
theorem6:
  box_x1_mol_l: [0.6, 0.95]     # the operating box of (4.87), (4.93)
  box_x2_K: [290, 350]
  cells: 16
  excursion_radius_x1_mol_l: 0.02   # an excursion's box around its start (halved up to twice)
  excursion_radius_x2_K: 4
controllers: [CM-SMC, A-SMC, Huang-ASMC, PC]
thesis:
  # Each row names the parameters its values belong to: the hash of what that row depends on
  # (smcverify compare --json: controllers[].parameters_fnv1a); a row whose parameters differ is not compared.
  table_4_3:                    # int e^2 / Tsim, int u^2 / Tsim, switchings (Tsim = 15 min)
    CM-SMC: {int_e2: 584.61, int_u2: 327.18, switchings: 28, parameters_fnv1a: "4a315ec5a67acf96"}
    A-SMC: {int_e2: 623.59, int_u2: 742.45, switchings: 257, parameters_fnv1a: "06ea0ece0f0661ad"}
    PC np=20: {int_e2: 605.90, int_u2: 564.23, switchings: 62, parameters_fnv1a: "40d2cf882d67eef8"}
