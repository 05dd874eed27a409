# How does coverage depend on the fleet size and on the wind, and does rigid-body flight
# change the answer? One-at-a-time sweeps (docs/design.md section 17) of the UAV count (4 to 20)
# and the wind speed (0 to 10 m/s; it drives the fire and, in rigid-body runs, pushes the
# vehicles), the other at train-1's value (15 UAVs, 5 m/s), for the balanced gains,
# kinematic and rigid-body (paper-quad, idealised energy so both pay alike), three
# replicates per point (launch jittered by 1 m) for the bands. 3000 steps (50 minutes).
# 2 parameters x 9 points x 2 models x 3 replicates = 108 runs: about 8 minutes on 2 cores.
# Findings: docs/sensitivity.md.
name: fleet-oat
description: coverage against UAV count and wind speed, kinematic and rigid-body
method: oat
scenarios: [train-1]
gains: paper-balanced
dynamics: [kinematic, rigid-body]
energy: idealised
steps: 3000
outputs: [coverage_final, coverage_mean, energy_remaining]
replicates: 3
seed: 1
oat:
  points: 9
parameters:
  - {name: scenario.fleet.uav_count, bounds: [4, 20]}        # every 2 UAVs
  - {name: scenario.fire.wind_speed_mps, bounds: [0, 10]}    # every 1.25 m/s
