# Training scenario 3: wind towards the south-south-west (250 deg), a little stronger than Table I.
# Everything not given here is the default: 33 heat sources drawn around (1000, 1000) m
# with a 60 m spread, 5 m cells, the 2000 m x 2000 m AOI, 15 UAVs, 6000 steps of 1 s.
# Keys, units, ranges and why these values: docs/configuration.md.
name: train-3
seed: 303                     # draws the ignition pattern (source positions, intensities)
fire:
  wind_direction_deg: 250     # the wind blows towards this, CCW from east (+x) [deg]
  wind_speed_mps: 6           # wind speed U [m/s]; Table I: 5
  spread_rate_m_per_min: 28   # head spread rate R [m/min]; Table I: 25
