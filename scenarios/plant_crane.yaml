kind: plant
format_version: 1
name: plant_crane
description: the gantry crane of examples/gantry_crane written as expressions, its trolley moved 1.5 m under 0.4 m/s
plant:                           # x' = f + g F, y_r = p; D = M + m sin(theta)^2 (no thesis example covers it)
  name: gantry crane (trolley position)
  states:
    - {name: p, unit: m, meaning: trolley position, range: [-1, 3], start: [-0.05, 0.05], f: "v", g: "0"}
    - name: v
      unit: m/s
      meaning: trolley velocity
      range: [-0.6, 0.6]
      start: [0, 0]
      f: "(m*sin(theta)*(9.81*cos(theta) + l*omega^2) - b*v)/(M + m*sin(theta)^2)"
      g: "1/(M + m*sin(theta)^2)"
    - {name: theta, unit: rad, meaning: rope angle from the vertical, range: [-0.35, 0.35], start: [-0.02, 0.02], f: "omega", g: "0"}
    - name: omega
      unit: rad/s
      meaning: rope angular rate
      range: [-1, 1]
      start: [0, 0]
      f: "-(((m*sin(theta)*(9.81*cos(theta) + l*omega^2) - b*v)/(M + m*sin(theta)^2))*cos(theta) + 9.81*sin(theta))/l"
      g: "-cos(theta)/(l*(M + m*sin(theta)^2))"
  parameters:
    - {name: M, unit: kg, meaning: trolley mass, range: [9, 11], nominal: 10}
    - {name: m, unit: kg, meaning: load mass, range: [0.5, 4], nominal: 2}
    - {name: l, unit: m, meaning: rope length, range: [0.8, 1.2], nominal: 1}
    - {name: b, unit: kg/s, meaning: viscous rail friction, range: [0.5, 2], nominal: 1}
  input: {name: F, unit: N, limit: 80}
  output: {name: p, unit: m, h: "p"}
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
simulation: {dt: 1.0e-3, steps: 25000}        # 25 s > tf = 21.5 s (smcverify bounds)
campaign: {seed: 3}
# The constrained phase: the trolley's start to its cruise at l = c_c (36 s on 2 threads; smcverify reach)
reach: {steps: 1500, cell_er: 2.0e-3, cell_ydot: 2.0e-3, split: 1, snap_every: 10, max_boxes: 200000}
