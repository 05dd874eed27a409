#pragma once
// Parameters of the paper's fire model (DESIGN section 4). Immutable once built.

#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace firetrack::fire {

/// One explicitly placed heat source.
struct HeatSourceSpec {
  double x_m = 0.0;                 // world x [m]
  double y_m = 0.0;                 // world y [m]
  double intensity_kw_per_m = 6.0;  // constant fireline intensity [kW/m], > 0
};

struct FireParams {
  double wind_direction_rad = 0.0;     // direction the wind blows towards, CCW from +x [rad]
  double wind_speed_mps = 5.0;         // U [m/s], [0, 30]; Table I: 5
  double spread_rate_m_per_min = 25.0; // R, head spread rate [m/min], (0, 200]; Table I: 25
  int source_count = 33;               // heat sources drawn when `sources` is empty; paper: 33
  core::Vec2 ignition_center_m{1000.0, 1000.0};  // centre of the drawn sources [m]
  double ignition_spread_m = 60.0;     // sd of the drawn sources around the centre [m]
  double intensity_mean_kw_per_m = 6.0;  // Normal(6, 2) truncated to [2, 10] (Table I)
  double intensity_sd_kw_per_m = 2.0;
  double intensity_min_kw_per_m = 2.0;
  double intensity_max_kw_per_m = 10.0;
  double cell_m = 5.0;                 // fire influence map cell size [m]
  std::uint64_t seed = 1;              // draws the sources
  std::vector<HeatSourceSpec> sources; // explicit sources; when set, nothing is drawn
};

}  // namespace firetrack::fire
