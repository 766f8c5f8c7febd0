kind: gantry_crane
format_version: 1
name: crane_relay
description: the trolley moved 1.5 m by the relay of Section 2.1.2 on its relative-degree form
relay: {lambda: 0.3, mu: 0.5}             # sigma = e' + lambda e (2.77); lambda 0.3 keeps |v| <= 0.3 x 1.55 m inside the operating box
reference: {w: 1.5}
initial: {p: [-0.05, 0.05], v: [0, 0], theta: [-0.02, 0.02], omega: [0, 0]}
simulation: {dt: 1.0e-3, steps: 25000}        # 25 s > t_r + the settling time 15.7 s (crane_smcverify bounds)
campaign: {seed: 5}
