#pragma once
// Ignition: the heat sources of a scenario, drawn portably from its seed or listed explicitly.

#include <vector>

#include "core/types.hpp"
#include "fire/fire_params.hpp"

namespace firetrack::fire {

struct HeatSource {
  core::Vec2 p_W;             // position in W [m]
  double intensity_kw_per_m;  // constant intensity [kW/m]
};

/// The explicit sources of `params`, or `source_count` sources drawn from `params.seed`:
/// per source x, y ~ Normal(centre, spread), then intensity ~ Normal(mean, sd) redrawn until
/// inside [min, max], in that order (docs/design.md section 4).
std::vector<HeatSource> MakeHeatSources(const FireParams& params);

}  // namespace firetrack::fire
