# calibrated by firetrack calibrate: body.mass_kg 1.9 -> 1.82188563, rotors.radius_m 0.19 -> 0.185458602, calibration.climb_rate_mps 2.12 -> 2.09362801; Bullet at 400 Hz: hover 138.24 W, climb 164.16 W, level 109.44 W
# The default airframe: a ~1.8 kg X-quadrotor with ~15-inch rotors, calibrated so that its
# physical hover, climb and level-flight power in Bullet match the paper's per-step energy
# constants (138.24 / 164.16 / 109.44 J per 1 s step): `firetrack calibrate` fitted
# body.mass_kg, rotors.radius_m and calibration.climb_rate_mps (the `free` list below) from
# 1.9 kg, 0.19 m and 2.12 m/s (docs/model.md, "Calibration"). The other values are those
# of a typical 15-inch carbon-frame quad of this class (e.g. a 650 mm wheelbase frame with
# 4 x 70 g motors, a 6S pack and 15x5 propellers); how each was arrived at is in docs/model.md
# ("Airframe"). Keys, units and ranges: docs/configuration.md ("Airframe files").
name: paper-quad
description: calibrated ~1.8 kg X-quadrotor with ~15-inch rotors, PX4-style cascade tuned in tests/control
body:
  mass_kg: 1.8218856335089657       # take-off mass, battery included [kg]; fitted (hover power)
  inertia_kg_m2: [0.025, 0.025, 0.045]  # principal moments about x_B, y_B, z_B: 4 motors of 70 g at 0.32 m (0.029 about z) plus frame and battery
  arm_length_m: 0.32                # hub to centre of mass: a 640 mm motor-to-motor diagonal
  collision_radius_m: 0.5           # contact sphere: arm plus rotor radius
  drag_area_side_m2: 0.018          # Cd x frontal area for horizontal flow: ~0.036 m^2 (frame, battery, motors) x Cd 0.5; 0.28 N of drag at 5 m/s
  drag_area_top_m2: 0.08            # Cd x plan area for vertical flow (frame, battery, rotor wake)
rotors:
  radius_m: 0.1854586024401385      # propeller radius (15-inch from the start); fitted (level-flight power)
  thrust_coefficient: 3.6e-5        # k_f [N s^2/rad^2]: 4.47 N per rotor in hover at 352 rad/s (3364 rpm), C_T = 0.0079
  torque_coefficient: 6.0e-7        # k_m [N m s^2/rad^2]: k_m / k_f = 0.0167 m, 0.074 N m of shaft torque in hover
  motor_time_constant_s: 0.03       # first-order lag of the rotor speed behind its command
  speed_min_rad_s: 100              # idle while armed: 0.36 N per rotor
  speed_max_rad_s: 540              # full throttle: 10.5 N per rotor, thrust-to-weight 2.35
environment:
  air_density_kg_m3: 1.225          # ISA sea level
controller:                         # PX4-style cascade (docs/design.md section 8), physical units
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
                                    # against every step, train-1 (hand-tuned, 15 UAVs, 6000 s): tracking error +0.45 %, coverage_mean -0.0003, mean power +0.46 % (physical RE 0.212 -> 0.209); the 5 m/s step unchanged within 10 ms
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
calibration:                        # `firetrack calibrate` (docs/design.md section 9; docs/model.md, "Calibration")
  hover_target_w: 138.24            # paper Table I hover energy per 1 s step [W]
  climb_target_w: 164.16            # paper Table I altitude energy per 1 s step [W]
  level_target_w: 109.44            # paper Table I linear energy per 1 s step [W]
  climb_rate_mps: 2.093628006204048 # climb rate of the climb regime [m/s]; fitted (climb power)
  level_speed_mps: 5.0              # speed of the level-flight regime [m/s]
  free: [body.mass_kg, rotors.radius_m, calibration.climb_rate_mps]  # fitted (docs/design.md section 9 and issue 5: mass, rotor radius, climb rate)
