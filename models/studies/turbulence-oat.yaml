# What does turbulence cost a rigid-body fleet? A one-at-a-time sweep (docs/design.md section
# 17) of the Dryden turbulence's W20 (MIL-F-8785C, low altitude; docs/model.md, "Wind") from
# calm to the standard's "severe" 45 kt, every 7.5 kt (light is point 3, moderate point 5,
# severe point 7), on train-1 with 15 UAVs of paper-quad under physical energy, flying the
# smooth field (the field without the paper's relay, whose full-speed dither would otherwise
# be most of what the vehicles do) with the gains tuned for it, and paper-quad's
# jerk-limited setpoint shaping. Four replicates per point (the launch jittered by 1 m and
# new turbulence streams) give the noise floor. 1500 steps (25 minutes).
# 7 points x 4 replicates = 28 runs: about 2 minutes on 2 cores.
# Findings: docs/model.md, "What turbulence costs".
name: turbulence-oat
description: tracking error, power, crashes and coverage of a rigid-body fleet against Dryden turbulence W20
method: oat
scenarios: [train-1]
gains: physical-balanced
airframe: paper-quad
uav_count: 15
steps: 1500
dynamics: rigid-body
energy: physical
field_mode: smooth
outputs: [tracking_error_mps, mean_power_w, crashed, coverage_final, unsteady_power_w]
replicates: 4
seed: 1
oat:
  points: 7
parameters:
  - {name: scenario.rigid_body.turbulence.w20_mps, bounds: [0, 23.15]}   # 0 to 45 kt (23.15 m/s), every 7.5 kt
