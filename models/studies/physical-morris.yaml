# Which physical parameters does a rigid-body fleet's power, energy, coverage and tracking
# hinge on? Morris screening (docs/design.md section 17) of eight factors of the vehicle, its
# controller, its battery and the co-simulation, around consistent-quad (paper-quad's
# rotors, controller and 1 MJ pack on a 1.23 kg dry airframe whose take-off mass includes
# the pack: docs/model.md, "Pack mass"), flying the balanced gains on train-1 with 15 UAVs
# under physical energy. The battery's capacity couples to its mass (body.dry_mass_kg and
# battery.specific_energy_wh_per_kg are set), so a bigger pack stores more and lifts less.
# Bounds keep every sample flyable: the heaviest (1.35 kg dry, 13 Ah: 3.07 kg) still has
# 22 % of the controller's collective ceiling above its hover thrust, enough for the 35 deg
# tilt limit.
# 8 trajectories x 9 points x 2 replicates = 144 runs of 1500 steps (25 min of flight):
# about 6.5 minutes on 2 cores (measured 6 min 25 s in issue 25); `--trajectories 2 --steps 300`
# runs in some 30 s.
# Findings: docs/sensitivity.md.
name: physical-morris
description: Morris screening of eight physical factors of a rigid-body fleet with a mass-coupled pack
method: morris
scenarios: [train-1]
gains: paper-balanced
airframe: consistent-quad
uav_count: 15
steps: 1500
dynamics: rigid-body
energy: physical
outputs: [mean_power_w, energy_remaining_physical, coverage_mean, tracking_error_mps]
replicates: 2
seed: 1
morris:
  trajectories: 8
  levels: 4
bootstrap:
  resamples: 1000
  confidence: 0.95
parameters:
  - {name: airframe.body.dry_mass_kg, bounds: [1.1, 1.35]}                  # the parts list's 1.227 kg +- 10 %
  - {name: airframe.battery.capacity_ah, bounds: [9, 13]}                   # 0.75 to 1.08 MJ; its pack 1.19 to 1.72 kg
  - {name: airframe.body.drag_area_side_m2, bounds: [0.009, 0.036], scale: log}  # half to twice the shipped 0.018 m^2
  - {name: airframe.rotors.radius_m, bounds: [0.165, 0.2]}                  # 13- to 15.7-inch propellers
  - {name: airframe.rotors.motor_time_constant_s, bounds: [0.015, 0.06], scale: log}  # half to twice the shipped 0.03 s
  - {name: airframe.controller.velocity_xy_p, bounds: [2, 5]}               # around the shipped 3.5 1/s
  - {name: scenario.rigid_body.wind_on_uav_scale, bounds: [0, 2]}           # no wind on the vehicles to twice the fire's
  - {name: scenario.rigid_body.power_sample_hz, bounds: [50, 400], scale: log}  # the rotor model's sample rate (shipped 100)
