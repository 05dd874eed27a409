#pragma once
// The FARSITE-grade fire's spread conditions over a landscape (docs/design.md section 22): per
// landscape cell, Rothermel's surface fire (fire/surface_fire.hpp) for the cell's fuel model,
// slope and upslope direction under one wind (uniform, or per cell for a gridded wind), as the
// local ellipse the perimeter needs.

#include <cstddef>
#include <vector>

#include "fire/farsite_params.hpp"
#include "fire/fuel_model.hpp"
#include "fire/landscape.hpp"
#include "fire/spread_conditions.hpp"
#include "fire/surface_fire.hpp"

namespace firetrack::fire {

/// The wind adjustment factor (midflame over 20-ft wind) as BehavePlus computes it (Albini and
/// Baughman 1979; Andrews 2012, RMRS-GTR-266): unsheltered 1.83 / ln((20 + 0.36 H) / (0.13 H))
/// with H the fuel bed depth in ft; sheltered, where the crown fill f = cover x crown ratio / 3
/// exceeds 5 %, 0.555 / (sqrt(f Hc) ln((20 + 0.36 Hc) / (0.13 Hc))) with Hc the canopy height
/// in ft. `canopy_cover` and `crown_ratio` are fractions.
double WindAdjustmentFactor(double fuel_depth_m, double canopy_cover, double canopy_height_m, double crown_ratio);

/// One landscape cell's fire under one wind.
struct CellSpread {
  LocalSpread ellipse;                   // head rate [m/s], LB, heading in W
  double heat_per_unit_area_kj_per_m2 = 0.0;
};

/// The front's outward normal speed [m/s] for the unit normal `n_W` in the ellipse `e`: the
/// support function of the Huygens ellipse, c (n.u) + sqrt(b^2 (n.u)^2 + a^2 (n.v)^2) with u
/// the heading and v across it (the head rate along u, the back rate against it).
double NormalSpreadRate_mps(const LocalSpread& e, const core::Vec2& n_W);

/// The landscape's cells under one wind, uniform or per cell: SpreadConditions for the perimeter, looked up by the
/// cell holding a point (clamped to the landscape).
class LandscapeSpread final : public SpreadConditions {
 public:
  /// Every cell of `landscape` under `wind`: the fuel beds of `fuels` at `params.moisture`,
  /// the wind adjustment factor given or per cell (WindAdjustmentFactor), the slope and
  /// upslope direction of the cell. Throws std::invalid_argument for a fuel number `fuels`
  /// lacks (config/ has refused those already).
  LandscapeSpread(const Landscape& landscape, const FuelCatalog& fuels, const FarsiteParams& params,
                  const OpenWind& wind);
  /// The same with a wind per landscape cell (`wind`: landscape.grid.cells(), index
  /// iy * nx + ix; a gridded wind, Landscape::wind). A cell that burns needs a finite wind;
  /// throws std::invalid_argument for another size, or for a burning cell's NaN wind. Wind
  /// equal in every cell gives the uniform constructor's cells bit for bit.
  LandscapeSpread(const Landscape& landscape, const FuelCatalog& fuels, const FarsiteParams& params,
                  const std::vector<OpenWind>& wind);

  LocalSpread At(const core::Vec2& p_W, double /*t_s*/) const override {
    return cells_[grid_.CellIndexAt(p_W)].ellipse;
  }
  const CellSpread& CellAt(const core::Vec2& p_W) const { return cells_[grid_.CellIndexAt(p_W)]; }
  const std::vector<CellSpread>& cells() const { return cells_; }

 private:
  // Both constructors: the cells under wind[stride x c] (stride 0: one wind for all).
  void Build(const Landscape& landscape, const FuelCatalog& fuels, const FarsiteParams& params, const OpenWind* wind,
             std::size_t stride);

  GridGeometry grid_;
  std::vector<CellSpread> cells_;  // per landscape cell
};

}  // namespace firetrack::fire
