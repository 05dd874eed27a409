#pragma once
// Parameters of the high-level potential-field controller (docs/design.md section 6): the scenario
// file's control section. Keys, units and ranges: PotentialFieldParamTable()
// (docs/configuration.md), which PotentialField's constructor checks.

#include "core/gains.hpp"
#include "core/param_table_fwd.hpp"

namespace firetrack::control {

/// How PF_fb and PF_fI act on the boundary points a UAV uses.
enum class BoundaryTarget {
  kNearest,   // the paper: one term per each of the m nearest associated points
  kCentroid,  // one term, weight m, towards the centroid of all associated points
};

/// How the resultant becomes a velocity setpoint (docs/design.md section 19, docs/model.md "Field
/// modes").
enum class FieldMode {
  kPaper,   // the paper: the resultant itself, saturated (an explicit Euler step of the field)
  kSmooth,  // a linearly implicit Euler step on the field's attracting directions, then saturated
};

struct PotentialFieldParams {
  int boundary_points = 5;              // m: boundary points used per UAV [-], [1, 100]
  BoundaryTarget boundary_target = BoundaryTarget::kNearest;  // nearest (the paper) or centroid
  FieldMode field_mode = FieldMode::kPaper;  // paper (bit for bit) or smooth (no relay at equilibrium)
  double neighbour_range_m = 300.0;     // air-to-air range, horizontal, inclusive [m], [0, 1e5] (Table I)
  double max_speed_mps = 5.0;           // horizontal saturation [m/s], (0, 50] (Table I)
  double max_climb_rate_mps = 2.0;      // vertical saturation, both ways [m/s], (0, 20]
  double min_altitude_m = 100.0;        // altitude band, lower end [m], (0, 1e4), below the max (paper section V)
  double max_altitude_m = 150.0;        // altitude band, upper end [m], (0, 1e4]
  double min_distance_m = 1.0;          // distances clamp below at this for magnitudes [m] (not a YAML key)
  double min_intensity = 1e-3;          // intensities clamp below at this [-] (not a YAML key)
};

/// The scenario file's control keys (control/potential_field_params.cpp); its check
/// between keys: min_altitude_m < max_altitude_m.
const core::ParamTable<PotentialFieldParams>& PotentialFieldParamTable();

}  // namespace firetrack::control
