#include "fire/heat_sources.hpp"

#include "core/rng.hpp"

namespace firetrack::fire {

std::vector<HeatSource> MakeHeatSources(const FireParams& params) {
  std::vector<HeatSource> sources;
  if (!params.sources.empty()) {
    for (const HeatSourceSpec& s : params.sources) {
      sources.push_back({core::Vec2(s.x_m, s.y_m), s.intensity_kw_per_m});
    }
    return sources;
  }
  core::Rng rng(params.seed);
  sources.reserve(params.source_count);
  for (int i = 0; i < params.source_count; ++i) {
    const double x = rng.Normal(params.ignition_center_m.x(), params.ignition_spread_m);
    const double y = rng.Normal(params.ignition_center_m.y(), params.ignition_spread_m);
    const double intensity =
        rng.TruncatedNormal(params.intensity_mean_kw_per_m, params.intensity_sd_kw_per_m,
                            params.intensity_min_kw_per_m, params.intensity_max_kw_per_m);
    sources.push_back({core::Vec2(x, y), intensity});
  }
  return sources;
}

}  // namespace firetrack::fire
