#pragma once
// Parameters of the wind a rigid-body UAV flies through (docs/design.md section 7, docs/model.md
// "Wind"): Dryden turbulence (MIL-F-8785C, low altitude), discrete 1-cosine gusts and the
// wind's shear with height. The scenario file's rigid_body.turbulence, rigid_body.shear and
// rigid_body.gusts sections (sim/scenario.cpp embeds the tables below).

#include <vector>

#include "core/param_table_fwd.hpp"
#include "core/types.hpp"

namespace firetrack::wind {

inline constexpr double kMetresPerFoot = 0.3048;          // exactly
inline constexpr double kMpsPerKnot = 1852.0 / 3600.0;    // exactly

/// MIL-F-8785C's named intensities: W20 of 15, 30 and 45 kt.
enum class TurbulenceLevel { kOff, kLight, kModerate, kSevere };

struct TurbulenceParams {
  TurbulenceLevel level = TurbulenceLevel::kOff;  // a shortcut for w20_mps (off: w20_mps as given)
  double w20_mps = 0.0;     // wind speed at 20 ft, W20 [m/s], [0, 100]; 0: no turbulence
};

/// W20 of a named level [m/s] (kOff: 0).
double LevelW20_mps(TurbulenceLevel level);
/// The W20 the turbulence has [m/s]: the level's, or w20_mps when the level is off.
double W20_mps(const TurbulenceParams& turbulence);
/// The level's name ("off", "light", "moderate", "severe") of a W20 that is one of them
/// (to 1e-9 relative: 23.15 m/s is 45 kt), else "custom".
const char* LevelName(double w20_mps);

enum class ShearLaw {
  kNone,   // the mean wind is the same at every height
  kPower,  // U(z) = U_ref (z / z_ref)^exponent
  kLog,    // U(z) = U_ref ln(z / z0) / ln(z_ref / z0) (MIL-F-8785C's form, z0 its roughness length)
};

struct ShearParams {
  ShearLaw law = ShearLaw::kNone;
  double exponent = 1.0 / 7.0;          // power law [-], [0, 1]
  double reference_height_m = 0.0;      // height at which the mean wind is the scenario's [m], (0, 1e4];
                                        // optional: required by a law other than none
  double roughness_length_m = 0.0457;   // log law z0 [m], (0, 10], below the reference height
                                        // (MIL-F-8785C: 0.15 ft for flight phase C)
};

/// The mean wind's factor at height z [m] (>= 0; 1 at the reference height, 1 everywhere
/// without shear; 0 at and below the ground, and at and below z0 under the log law).
double ShearFactor(const ShearParams& shear, double z_m);

/// One discrete gust (MIL-F-8785C's 1-cosine shape) met at start_s by every UAV: over the
/// distance x the air has carried it past the UAV, v = (v_m / 2)(1 - cos(pi x / d_m)) for
/// 0 <= x <= d_m, v_m beyond (a step gust; a later gust of opposite sign ends it).
struct GustParams {
  double start_s = 0.0;                         // time the UAVs meet it [s], [0, 1e7]
  double length_m = 120.0;                      // build-up length d_m [m], (0, 1e5]
  core::Vec3 amplitude_mps = core::Vec3::Zero();  // v_m along the gust direction, across it (to its
                                                // left) and up [m/s], each [-100, 100]
  double direction_rad = 0.0;                   // direction of the first axis, CCW from east [rad]
  bool direction_given = false;                 // false: the mean wind's direction
};

/// The gust's speed at distance x into it [m/s] for build-up length d_m > 0 and amplitude v_m.
double OneMinusCosineGust(double x_m, double d_m, double v_m);

/// The turbulence section's keys (a file gives a level other than off or w20_mps, not both); a scenario nests
/// it in rigid_body.
const core::ParamTable<TurbulenceParams>& TurbulenceParamTable();
/// The shear section's keys; its checks: a law needs reference_height_m, the log law a
/// roughness length below it.
const core::ParamTable<ShearParams>& ShearParamTable();
/// The keys of one element of rigid_body.gusts (read by config/'s list reader).
const core::ParamTable<GustParams>& GustParamTable();

}  // namespace firetrack::wind
