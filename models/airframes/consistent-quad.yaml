# A physically consistent counterpart of paper-quad (docs/model.md, "Pack mass"): the same
# rotors, environment, power model, controller and 1 MJ battery, but the take-off mass is
# not calibrated to the paper's energy constants. It is the airframe's own parts list below
# (body.dry_mass_kg) plus the mass of the 1 MJ pack at a pack-level specific energy of
# 175 Wh/kg (battery.specific_energy_wh_per_kg): take-off mass = dry mass + stored energy /
# specific energy (sim::ResolvePackMass), so a bigger pack costs lift.
#
# Parts list (dry mass, without the battery), masses typical of the class:
#   frame, 650 mm class carbon (centre plates, 4 arms, motor mounts, landing gear)  550 g
#   4 motors of 70 g (as paper-quad's)                                             280 g
#   4 ESCs of 25 g (30-40 A, with leads)                                           100 g
#   4 propellers, 15-inch carbon, of 18 g                                           72 g
#   flight controller 40 g, GNSS + compass 35 g, telemetry radio 25 g,
#     RC receiver 10 g, power module 15 g                                          125 g
#   wiring, power distribution, connectors, battery tray and straps, screws        100 g
#   sum                                                                           1227 g
# Pack: 1e6 J = 277.8 Wh at 175 Wh/kg = 1.587 kg (S. D. Prior gives 150-200 Wh/kg for
# lithium-polymer packs: https://doi.org/10.1201/9780429428364-2). Take-off mass 2.814 kg,
# the pack 56 % of it. Flying it: hover at 438 rad/s of the rotors' 540 (thrust 66 % of
# full); thrust-to-weight 1.52 at full speed and 1.37 at the controller's 0.9 collective
# ceiling, below the usual ~2 for multirotors: the paper-quad rotors lift it with a limited
# margin (enough for the 35 degree tilt limit, 1 / cos 35 = 1.22, and the paper's 2 m/s
# climbs). Hover, climb and level power: `firetrack calibrate --check --airframe
# consistent-quad` (docs/model.md, "Pack mass"). Keys, units and ranges:
# docs/configuration.md ("Airframe files").
name: consistent-quad
description: paper-quad's rotors, controller and 1 MJ pack on a 1.23 kg dry airframe, take-off mass from its parts, not calibrated
body:
  dry_mass_kg: 1.227                # the parts list above; the take-off mass adds the pack (body.mass_kg is derived, not given)
  inertia_kg_m2: [0.028, 0.033, 0.057]  # motors, props and ESCs on the arms (0.036 about z), arms, plates and a 1.59 kg pack (0.20 x 0.09 x 0.065 m, 3 cm below the centre)
  arm_length_m: 0.32                # as paper-quad: a 640 mm motor-to-motor diagonal
  collision_radius_m: 0.5           # contact sphere: arm plus rotor radius
  drag_area_side_m2: 0.018          # as paper-quad (same frame; the larger pack's frontal area is not added)
  drag_area_top_m2: 0.08            # as paper-quad
rotors:                             # paper-quad's rotors, unchanged
  radius_m: 0.1854586024401385      # propeller radius: paper-quad's (calibrated there), a 14.6-inch propeller
  thrust_coefficient: 3.6e-5        # k_f [N s^2/rad^2]: 6.90 N per rotor in hover at 438 rad/s (4181 rpm)
  torque_coefficient: 6.0e-7        # k_m [N m s^2/rad^2]: k_m / k_f = 0.0167 m
  motor_time_constant_s: 0.03       # first-order lag of the rotor speed behind its command
  speed_min_rad_s: 100              # idle while armed: 0.36 N per rotor
  speed_max_rad_s: 540              # full throttle: 10.5 N per rotor, thrust-to-weight 1.52 at 2.814 kg
environment:
  air_density_kg_m3: 1.225          # ISA sea level
controller:                         # paper-quad's cascade, unchanged (docs/design.md section 8), physical units
  velocity_xy_p: 3.5                # [1/s]; DESIGN: settles a 0 -> 5 m/s step in under 3 s (PX4's 1.8 takes ~9 s)
  velocity_xy_i: 0.8                # [1/s^2]; removes the drag and wind offset
  velocity_xy_d: 0.0                # [-]
  velocity_z_p: 6.0                 # [1/s]; a 2 m/s climb settles in 0.5 s (PX4's 4 overshoots it by 8 %)
  velocity_z_i: 1.5                 # [1/s^2]; trims the weight and vertical drag
  velocity_z_d: 0.0                 # [-]
  velocity_integrator_max_mps2: 5.0 # clamp of the velocity integrators: carries drag up to ~19 m/s of airspeed
  anti_windup_scale: 2.0            # back-calculation dI = K_i (e - scale / K_p x cut acceleration) h (PX4: 2)
  velocity_integrator_hold: true    # hold an axis' integrator while its P part alone saturates (a 5 -> -5 m/s reversal settles in 1.8 s, not 9 s)
  max_tilt_deg: 35                  # thrust tilt limit
  thrust_min_fraction: 0.1          # collective thrust limits, fractions of 4 k_f w_max^2
  thrust_max_fraction: 0.9          # leaves 10 % of the thrust for attitude control
  max_descent_rate_mps: 3.0         # about 0.75 v_h: keeps out of the vortex ring state
  max_ascent_rate_mps: 5.0
  attitude_roll_pitch_p: 6.5        # [1/s]; PX4's MC_ROLL_P / MC_PITCH_P
  attitude_yaw_p: 2.8               # [1/s]; PX4's MC_YAW_P
  rate_roll_pitch_max_deg_s: 220    # PX4's MC_ROLLRATE_MAX
  rate_yaw_max_deg_s: 200           # PX4's MC_YAWRATE_MAX
  rate_p: [25.0, 25.0, 10.0]        # body-rate P per axis (roll, pitch, yaw) [1/s]: damping 0.58 with the 0.03 s motor lag
  rate_i: [10.0, 10.0, 5.0]         # body-rate I per axis [1/s^2]: trims a constant torque in ~2.5 s
  rate_d: [0.0, 0.0, 0.0]           # body-rate D per axis [-]: on the measurement it only slowed the loop
  rate_integrator_max_rad_s2: 20.0  # per-axis clamp of the rate integrators
  velocity_loop_hz: 100             # velocity loop, thrust vector and attitude setpoint every 4th physics step at 400 Hz (PX4: EKF2's 100 Hz)
  attitude_loop_hz: 200             # attitude P every 2nd step; rate loop and mixer every step. Absent keys: every step (docs/model.md, "Loop rates")
                                    # against every step, train-1 (hand-tuned, 15 UAVs, 6000 s): tracking error +0.56 %, coverage_mean -0.0011, mean power +0.15 %; the 5 m/s step unchanged within 10 ms
  setpoint_shaping: jerk-limited    # PX4's auto-mode S-curves on the field's setpoint, acceleration fed forward (docs/design.md section 19; docs/model.md, "Setpoint shaping")
  max_accel_hor_mps2: 3.0           # per horizontal axis; PX4's MPC_ACC_HOR default: the 0 -> 5 m/s step peaks at 20 deg of tilt, not 35
  max_jerk_mps3: 4.0                # every axis; PX4's MPC_JERK_AUTO default: the 0 -> 5 m/s profile takes 5/3 + 3/4 = 2.42 s
  max_accel_up_mps2: 4.0            # PX4's MPC_ACC_UP_MAX default
  max_accel_down_mps2: 3.0          # PX4's MPC_ACC_DOWN_MAX default
power:                              # rotor power model (docs/design.md section 9; energy/rotor_power_params.hpp)
  induced_power_factor: 0.15        # k in (1 + k) T v_i [-]: tip loss and uneven inflow, Leishman's hover kappa 1.15
  profile_drag_coefficient: 0.012   # delta, mean blade drag coefficient [-]: 0.01 on helicopters, more at Re ~1e5
  solidity: 0.1                     # s, blade area / disc area [-]: 2 blades x 30 mm chord at R = 0.19 m
  electrical_efficiency: 0.8        # eta = shaft / battery power [-]: ~0.85 motor x ~0.95 ESC near hover
  avionics_power_w: 5.0             # constant draw [W]: flight controller, GNSS, telemetry radio, sensors
battery:                            # equivalent circuit on CVODE (energy/battery_params.hpp): a 6S LiPo storing 1 MJ
  series_cells: 6                   # cells in series
  capacity_ah: 11.99929924092433    # Q [Ah]: makes the stored energy 1e6 J with the OCV table below
  r0_ohm: 0.018                     # series resistance of the pack: 6 x 3 mOhm
  r1_ohm: 0.012                     # RC-pair resistance of the pack: 6 x 2 mOhm
  c1_f: 3750.0                      # RC-pair capacitance [F]: tau = R1 C1 = 45 s of polarisation
  cutoff_cell_v: 3.0                # empty when the loaded cell voltage falls to this [V]: LiPo minimum
  soc_floor: 0.0                    # empty below this SoC: the whole 1 MJ is usable
  initial_soc: 1.0                  # a full pack at the start
  specific_energy_wh_per_kg: 175    # pack level: the middle of the 150-200 Wh/kg that Prior gives for LiPo packs (doi:10.1201/9780429428364-2)
  ocv_curve:                        # [soc, cell_v]: AMPOW's rested LiPo chart, 1S column, every 5 %
    - [0.00, 3.27]
    - [0.05, 3.61]
    - [0.10, 3.69]
    - [0.15, 3.71]
    - [0.20, 3.73]
    - [0.25, 3.75]
    - [0.30, 3.77]
    - [0.35, 3.79]
    - [0.40, 3.80]
    - [0.45, 3.82]
    - [0.50, 3.84]
    - [0.55, 3.85]
    - [0.60, 3.87]
    - [0.65, 3.91]
    - [0.70, 3.95]
    - [0.75, 3.98]
    - [0.80, 4.02]
    - [0.85, 4.08]
    - [0.90, 4.11]
    - [0.95, 4.15]
    - [1.00, 4.20]
calibration:                        # the paper's targets, for comparison (`firetrack calibrate --check` reports the residuals)
  hover_target_w: 138.24            # paper Table I hover energy per 1 s step [W]
  climb_target_w: 164.16            # paper Table I altitude energy per 1 s step [W]
  level_target_w: 109.44            # paper Table I linear energy per 1 s step [W]
  climb_rate_mps: 2.093628006204048 # climb rate of the climb regime [m/s]: paper-quad's, so the powers compare
  level_speed_mps: 5.0              # speed of the level-flight regime [m/s]
  free: []                          # not calibrated: `firetrack calibrate --check` flies the three regimes as they are
