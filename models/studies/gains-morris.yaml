# Which potential-field gains do coverage and energy hinge on, around the balanced solution?
# Morris screening (docs/design.md section 17) of the ten genes of the three terms the balanced
# solution (models/gains/paper-balanced.yaml) uses: PF_nd (neighbours), PF_fb (boundary
# distance) and PF_alt (altitude), plus PF_fI's c7: the six genes it sets (c2, e2, c5, e5,
# c9, e9) and four coefficients it leaves at 0 whose terms would switch on (c1, c6, c7, c10,
# each with its exponent at the balanced value, so c d^0 = c: a constant pull or push).
# Kinematic flight, idealised energy, the three training scenarios, 15 UAVs, 6000 steps,
# two replicates (the second jitters the launch by 1 m) for the noise floor.
# 10 trajectories x 11 points x 3 scenarios x 2 replicates = 660 runs: about a minute on
# 2 cores. Findings: docs/sensitivity.md.
name: gains-morris
description: Morris screening of ten potential-field genes around the balanced solution, kinematic
method: morris
scenarios: [train-1, train-2, train-3]
gains: paper-balanced
dynamics: kinematic
energy: idealised
outputs: [coverage_final, coverage_mean, energy_remaining]
replicates: 2
seed: 1
morris:
  trajectories: 10
  levels: 4
bootstrap:
  resamples: 1000
  confidence: 0.95
parameters:
  - {name: gains.c1, bounds: [0, 2]}                      # attraction to each neighbour (balanced: 0)
  - {name: gains.c2, bounds: [3000, 300000], scale: log}  # repulsion from each neighbour (balanced: 28170)
  - {name: gains.e2, bounds: [-1.5, -0.5]}                # its distance exponent (balanced: -1.07)
  - {name: gains.c5, bounds: [0.05, 5], scale: log}       # attraction to the m boundary points (balanced: 0.5)
  - {name: gains.e5, bounds: [0.5, 1.5]}                  # its distance exponent (balanced: 1)
  - {name: gains.c6, bounds: [0, 2]}                      # repulsion from the m boundary points (balanced: 0)
  - {name: gains.c7, bounds: [0, 2]}                      # attraction by the points' intensity (balanced: 0)
  - {name: gains.c9, bounds: [1000, 100000], scale: log}  # climb term c9 h^e9 (balanced: 10000)
  - {name: gains.e9, bounds: [0.5, 1.5]}                  # its altitude exponent (balanced: 1)
  - {name: gains.c10, bounds: [0, 500000]}                # constant sink term (balanced: 0); c9 h is ~1e6 at 100 m
