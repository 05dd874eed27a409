# What does turbulence cost a rigid-body fleet? A one-at-a-time sweep (docs/design.md section
# 17) of the Dryden turbulence's W20 (MIL-F-8785C, low altitude; docs/model.md, "Wind") over
# the standard's levels: calm, light (15 kt), moderate (30 kt) and severe (45 kt), on
# train-1 with 15 UAVs of paper-quad under physical energy, flying the
# smooth field (the field without the paper's relay, whose full-speed dither would otherwise
# be most of what the vehicles do) with the gains tuned for it, and paper-quad's
# jerk-limited setpoint shaping. Eight replicates per point (the launch jittered by 1 m and
# new turbulence streams) give the noise floor; the paper's 6000 steps (100 minutes), since
# vertical turbulence swings each UAV's power by about +-46 W at severe while its mean effect
# is about -0.6 % (docs/model.md): shorter runs or fewer replicates leave it in the noise.
# 4 points x 8 replicates = 32 runs: about 7 minutes on 2 cores;
# `--steps 600 --replicates 2` runs in 20 s.
# Findings: docs/model.md, "What turbulence costs".
name: turbulence-oat
description: tracking error, power, crashes and coverage of a rigid-body fleet against Dryden turbulence W20
method: oat
scenarios: [train-1]
gains: physical-balanced
airframe: paper-quad
uav_count: 15
steps: 6000
dynamics: rigid-body
energy: physical
field_mode: smooth
outputs: [tracking_error_mps, mean_power_w, crashed, coverage_final, unsteady_power_w]
replicates: 8
seed: 1
oat:
  points: 4
parameters:
  - {name: scenario.rigid_body.turbulence.w20_mps, bounds: [0, 23.15]}   # 0, 15, 30, 45 kt (23.15 m/s)
