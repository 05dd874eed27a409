#pragma once
// Parameters of the high-level potential-field controller (DESIGN section 6).

#include "core/gains.hpp"

namespace firetrack::control {

/// How PF_fb and PF_fI act on the boundary points a UAV uses.
enum class BoundaryTarget {
  kNearest,   // the paper: one term per each of the m nearest associated points
  kCentroid,  // one term, weight m, towards the centroid of all associated points
};

struct PotentialFieldParams {
  int boundary_points = 5;              // m: boundary points used per UAV, [1, 100]
  BoundaryTarget boundary_target = BoundaryTarget::kNearest;
  double neighbour_range_m = 300.0;     // air-to-air range (Table I), horizontal, inclusive
  double max_speed_mps = 5.0;           // horizontal saturation (Table I)
  double max_climb_rate_mps = 2.0;      // vertical saturation, both ways
  double min_altitude_m = 100.0;        // altitude band (paper section V)
  double max_altitude_m = 150.0;
  double min_distance_m = 1.0;          // distances clamp below at this for magnitudes
  double min_intensity = 1e-3;          // intensities clamp below at this
};

}  // namespace firetrack::control
