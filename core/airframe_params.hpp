#pragma once
// Physical description of an X-configuration quadrotor (docs/design.md section 7), shared by the
// rigid-body dynamics (forces and inertia), the low-level controller (allocation, limits)
// and the rotor power model. Defaults: models/airframes/paper-quad.yaml, a 1.8219 kg
// quadrotor with 15-inch-class rotors (radius 0.18546 m) whose mass, rotor radius and
// calibration climb rate `firetrack calibrate` fitted to the paper's energy constants
// (docs/model.md, "Calibration"). Keys, units and ranges: AirframeParamTable() (the
// airframe file's body, rotors and environment sections; docs/configuration.md).
//
// Rotor layout in the body frame B (x forward, y left, z up), order FR, RL, FL, RR (PX4's
// quad-X numbering): the hubs sit at (+-a, -+a, 0) with a = arm_length_m / sqrt(2):
//   FR (+a, -a)  spins CCW seen from above     FL (+a, +a)  spins CW
//   RL (-a, +a)  spins CCW                     RR (-a, -a)  spins CW
// A rotor spinning CCW (its angular velocity along +z_B) pushes the body with a yaw
// reaction torque -k_m w^2 about z_B; a CW rotor with +k_m w^2.

#include <array>
#include <cmath>

#include "core/param_table_fwd.hpp"
#include "core/types.hpp"

namespace firetrack::core {

struct AirframeParams {
  double mass_kg = 1.8218856335089657;        // take-off mass [kg], (0, 1000]; calibrated (hover power)
  double dry_mass_kg = 0.0;                   // mass without the battery [kg], [0.01, 999]; 0: not given
  Vec3 inertia_kg_m2{0.025, 0.025, 0.045};    // principal moments about x_B, y_B, z_B [kg m^2], each (0, 1e4], a triangle
  double arm_length_m = 0.32;                 // hub distance from the centre of mass [m], (0, 10]
  double rotor_radius_m = 0.1854586024401385; // rotor radius R [m], (0, 5], 2 R < sqrt(2) arm; calibrated (level power)
  double thrust_coefficient = 3.6e-5;         // k_f: thrust T = k_f w^2 [N s^2/rad^2], (0, 1]
  double torque_coefficient = 6.0e-7;         // k_m: reaction torque Q = k_m w^2 [N m s^2/rad^2], (0, 1]
  double motor_time_constant_s = 0.03;        // first-order lag of the rotor speed [s], (0, 1]
  double rotor_speed_min_rad_s = 100.0;       // idle rotor speed while armed [rad/s], [0, 1e5), below the max
  double rotor_speed_max_rad_s = 540.0;       // full-throttle rotor speed [rad/s], (0, 1e5]
  double drag_area_side_m2 = 0.018;           // S_fp: Cd x frontal area for horizontal air flow [m^2], [0, 100]
  double drag_area_top_m2 = 0.08;             // S_top: Cd x area for vertical air flow [m^2], [0, 100]
  double collision_radius_m = 0.5;            // radius of the contact sphere [m], (0, 20]
  double air_density_kg_m3 = 1.225;           // rho [kg/m^3], (0, 10]; ISA sea level

  /// Hub position of rotor i (0..3, order FR, RL, FL, RR) in B [m].
  Vec3 RotorPosition_B(int i) const {
    const double a = arm_length_m / std::sqrt(2.0);
    static constexpr std::array<double, 4> kX{+1.0, -1.0, +1.0, -1.0};
    static constexpr std::array<double, 4> kY{-1.0, +1.0, +1.0, -1.0};
    return Vec3(kX[i] * a, kY[i] * a, 0.0);
  }
  /// +1 for a rotor spinning CCW seen from above (FR, RL), -1 for CW (FL, RR).
  static constexpr double SpinDirection(int i) { return i < 2 ? 1.0 : -1.0; }
  /// Thrust of one rotor at speed w [N].
  double RotorThrust_n(double w_rad_s) const { return thrust_coefficient * w_rad_s * w_rad_s; }
  /// Rotor speed that gives thrust t >= 0 [rad/s] (not clamped to the speed limits).
  double RotorSpeedFor_rad_s(double thrust_n) const { return std::sqrt(thrust_n / thrust_coefficient); }
  /// Rotor speed at which the four rotors together carry the weight [rad/s].
  double HoverRotorSpeed_rad_s() const { return RotorSpeedFor_rad_s(mass_kg * kGravity / 4.0); }
  /// True when the take-off mass is the dry mass plus the pack's (body.dry_mass_kg given;
  /// sim::ResolvePackMass keeps mass_kg at that sum).
  bool MassFromPack() const { return dry_mass_kg != 0.0; }
  /// The key that sets the take-off mass, for messages: body.mass_kg or body.dry_mass_kg.
  const char* MassKey() const { return MassFromPack() ? "body.dry_mass_kg" : "body.mass_kg"; }
  /// The take-off mass as messages name it: "body.mass_kg" or "(body.dry_mass_kg + pack mass)".
  const char* MassText() const { return MassFromPack() ? "(body.dry_mass_kg + pack mass)" : "body.mass_kg"; }
};

/// The airframe file's body, rotors and environment keys (core/airframe_params.cpp).
const ParamTable<AirframeParams>& AirframeParamTable();

/// The airframe's checks between keys: inertia triangle inequalities, idle speed below
/// full speed, idle thrust below the weight (it can descend), rotors that do not overlap.
Verdict AirframeParamsVerdict(const AirframeParams& airframe);

/// Throws std::invalid_argument("<who>: ...") unless every key is in range and the checks
/// between keys hold (the table's Validate).
void ValidateAirframeParams(const AirframeParams& airframe, const char* who);

}  // namespace firetrack::core
