# The shipped landscape under a gridded wind (docs/landscapes.md, "Wind rasters"): the ridge
# scenario with the WindNinja-like wind pair of scripts/make_ridge_landscape.py instead of
# one wind, 100 m wind cells over the 20 m landscape. The same 6 m/s from the south-west flows
# in; it speeds up over the knoll and the ridge's crest, slows in the ridge's lee, splits
# around the knoll and turns along the valley at the ridge's foot. fire.wind_* still set the
# mean wind on the rigid-body UAVs; the fire ignores them. Everything else is ridge.yaml's.
# Keys, units, ranges and why these values: docs/configuration.md.
name: ridge-gridded-wind
seed: 301
fire:
  model: farsite
  wind_direction_deg: 45        # the UAVs' mean wind: towards the north-east [deg]
  wind_speed_mps: 6             # the UAVs' mean wind [m/s]
  ignition_center_m: [700, 600] # one point ignition at t = 0, in the grass
  landscape:
    elevation: ../landscapes/ridge-elevation.asc
    fuel: ../landscapes/ridge-fuel.asc
    wind_speed: ../landscapes/ridge-wind-speed.asc          # 20-ft wind [m/s]
    wind_direction: ../landscapes/ridge-wind-direction.asc  # blowing from, CW from north [deg]
  moisture:                     # behave's test-case moistures [%]
    dead_1h_pct: 6
    dead_10h_pct: 7
    dead_100h_pct: 8
    live_herb_pct: 60
    live_woody_pct: 90
