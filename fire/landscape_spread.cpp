#include "fire/landscape_spread.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include "fire/richards_velocity.hpp"

namespace firetrack::fire {
namespace {

constexpr double kFtPerM = 1.0 / 0.3048;          // [ft/m]
constexpr double kSecondsPerMinute = 60.0;
constexpr double kPercent = 100.0;
// Albini and Baughman (1979) as BehavePlus writes them, heights in ft.
constexpr double kUnshelteredCoefficient = 1.83;
constexpr double kShelteredCoefficient = 0.555;
constexpr double kLogNumeratorFt = 20.0;          // the 20-ft wind's height [ft]
constexpr double kLogHeightFactor = 0.36;
constexpr double kLogRoughnessFactor = 0.13;
constexpr double kCrownFillSheltered = 0.05;      // crown fill above which the fuel is sheltered [-]
constexpr double kCrownFillDivisor = 3.0;         // f = cover x crown ratio / 3

double LogProfile(double height_ft) {
  return std::log((kLogNumeratorFt + kLogHeightFactor * height_ft) / (kLogRoughnessFactor * height_ft));
}

FuelMoisture Fractions(const FuelMoisturePct& m) {
  return {m.dead_1h / kPercent, m.dead_10h / kPercent, m.dead_100h / kPercent, m.live_herb / kPercent,
          m.live_woody / kPercent};
}

}  // namespace

double WindAdjustmentFactor(double fuel_depth_m, double canopy_cover, double canopy_height_m, double crown_ratio) {
  const double crown_fill = canopy_cover * crown_ratio / kCrownFillDivisor;
  if (crown_fill > kCrownFillSheltered && canopy_height_m > 0.0) {
    const double hc_ft = canopy_height_m * kFtPerM;
    return kShelteredCoefficient / (std::sqrt(crown_fill * hc_ft) * LogProfile(hc_ft));
  }
  if (!(fuel_depth_m > 0.0)) return 0.0;  // no fuel bed: nothing to adjust (it does not burn)
  return kUnshelteredCoefficient / LogProfile(fuel_depth_m * kFtPerM);
}

double NormalSpreadRate_mps(const LocalSpread& e, const core::Vec2& n_W) {
  const EllipseRates r = MakeEllipseRates(e);
  const core::Vec2 u(std::cos(e.heading_rad), std::sin(e.heading_rad));
  const double along = n_W.dot(u), across = n_W.x() * u.y() - n_W.y() * u.x();
  return r.centre_offset_mps * along +
         std::sqrt(r.semi_major_mps * r.semi_major_mps * along * along +
                   r.semi_minor_mps * r.semi_minor_mps * across * across);
}

LandscapeSpread::LandscapeSpread(const Landscape& landscape, const FuelCatalog& fuels, const FarsiteParams& params,
                                 const OpenWind& wind)
    : grid_(landscape.grid), cells_(landscape.grid.cells()) {
  Build(landscape, fuels, params, &wind, 0);
}

LandscapeSpread::LandscapeSpread(const Landscape& landscape, const FuelCatalog& fuels, const FarsiteParams& params,
                                 const std::vector<OpenWind>& wind)
    : grid_(landscape.grid), cells_(landscape.grid.cells()) {
  if (wind.size() != cells_.size()) {
    throw std::invalid_argument("LandscapeSpread: " + std::to_string(wind.size()) + " winds for " +
                                std::to_string(cells_.size()) + " landscape cells");
  }
  Build(landscape, fuels, params, wind.data(), 1);
}

void LandscapeSpread::Build(const Landscape& landscape, const FuelCatalog& fuels, const FarsiteParams& params,
                            const OpenWind* winds, std::size_t stride) {
  // One fuel bed per fuel model the landscape holds (moisture is the same everywhere).
  const FuelMoisture moisture = Fractions(params.moisture);
  std::map<int, std::pair<const FuelModel*, SurfaceFuelbed>> beds;
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    const int number = landscape.fuel[c];
    if (number == Landscape::kNoFuel || std::isnan(landscape.elevation_m[c])) continue;  // does not burn
    auto it = beds.find(number);
    if (it == beds.end()) {
      const FuelModel* model = fuels.FindNumber(number);
      if (!model) throw std::invalid_argument("LandscapeSpread: no fuel model " + std::to_string(number));
      it = beds.emplace(number, std::pair{model, ComputeSurfaceFuelbed(*model, moisture)}).first;
    }
    const auto& [model, bed] = it->second;
    if (!bed.burns) continue;
    const double cover = landscape.canopy_cover.empty() ? 0.0 : landscape.canopy_cover[c];
    const double waf = params.wind_adjustment_factor > 0.0
                           ? params.wind_adjustment_factor
                           : WindAdjustmentFactor(model->depth_m, cover, params.canopy_height_m, params.crown_ratio);
    const double upslope = landscape.terrain.upslope_rad[c];
    const OpenWind& wind = winds[stride * c];
    if (!std::isfinite(wind.speed_mps) || !std::isfinite(wind.direction_rad)) {
      throw std::invalid_argument("LandscapeSpread: no wind for the burning landscape cell " + std::to_string(c));
    }
    SurfaceWindSlope ws;
    ws.midflame_wind_mps = waf * wind.speed_mps;
    ws.wind_direction_rad = upslope - wind.direction_rad;  // clockwise from upslope
    ws.slope = std::min<double>(landscape.terrain.slope[c], kMaxSlope);  // steeper than 76 deg: as 76 deg
    ws.wind_limit = params.wind_limit;
    const SurfaceFire f = ComputeSurfaceFire(bed, ws);
    cells_[c].ellipse = {f.spread_rate_m_per_min / kSecondsPerMinute, f.length_to_breadth,
                         upslope - f.direction_of_max_spread_rad};
    cells_[c].heat_per_unit_area_kj_per_m2 = f.heat_per_unit_area_kj_per_m2;
  }
}

}  // namespace firetrack::fire
