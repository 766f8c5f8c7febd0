kind: sliding_methods
format_version: 1
name: sliding_methods
description: Chapter 2, the textbook sliding-mode methods (unit vector, boundary layer, integral SMC, MIMO relay, fast terminal SM), each with the bound its section promises checked on seeded random test systems
campaign:
  seed: 2114
  runs: 20                      # per method; smcverify report uses min(--runs, this)
