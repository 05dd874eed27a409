#include "fire/farsite_fire.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "fire/burnt_raster.hpp"
#include "fire/fire_fronts.hpp"
#include "fire/landscape_spread.hpp"

namespace firetrack::fire {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSpacingPerResolution = 0.25;  // the shortest edge: a quarter of the longest

// The wind periods of the run: fire.wind_* from 0, then the schedule's entries; or, with a
// gridded wind (Landscape::wind), one period of that field, constant in time.
struct WindPeriods {
  std::vector<double> start_s;
  std::vector<OpenWind> wind;                    // per period: the uniform wind
  const std::vector<OpenWind>* field = nullptr;  // the gridded wind per landscape cell; nullptr: none

  explicit WindPeriods(const FireParams& p) {
    start_s.push_back(0.0);
    wind.push_back({p.wind_speed_mps, p.wind_direction_rad});
    const Landscape* l = p.farsite.inputs.landscape.get();
    if (l && !l->wind.empty()) {
      if (!p.farsite.wind_schedule.empty()) {
        throw std::invalid_argument("BurnFarsite: a gridded wind (Landscape::wind) and a wind schedule exclude each other");
      }
      field = &l->wind;
      return;
    }
    for (const WindPeriod& w : p.farsite.wind_schedule) {
      if (w.start_s <= start_s.back()) {  // an entry at 0 replaces fire.wind_*
        wind.back() = {w.speed_mps, w.direction_rad};
        continue;
      }
      start_s.push_back(w.start_s);
      wind.push_back({w.speed_mps, w.direction_rad});
    }
  }
  double EndOf(std::size_t i) const { return i + 1 < start_s.size() ? start_s[i + 1] : kInf; }
  // The wind at p_W in period i: the gridded wind of the landscape cell holding it where it
  // has one, else the period's uniform wind.
  OpenWind At(std::size_t i, const Landscape& l, const core::Vec2& p_W) const {
    if (field) {
      const OpenWind& w = (*field)[l.grid.CellIndexAt(p_W)];
      if (std::isfinite(w.speed_mps) && std::isfinite(w.direction_rad)) return w;
    }
    return wind[i];
  }
};

PerimeterSettings SettingsOf(const FarsiteParams& f) {
  PerimeterSettings s;
  s.max_spacing_m = f.perimeter_resolution_m;
  s.max_move_m = f.distance_resolution_m;
  s.min_spacing_m = std::max(f.distance_resolution_m, kSpacingPerResolution * f.perimeter_resolution_m);
  return s;
}

void Ignite(FireFronts& fronts, const IgnitionSpec& g, const OpenWind& wind) {
  const core::Vec2 start(g.x_m, g.y_m);
  if (g.line_length_m > 0.0) {
    const core::Vec2 end = start + g.line_length_m * core::Vec2(std::cos(g.line_direction_rad), std::sin(g.line_direction_rad));
    fronts.IgnitePolyline({start, end});
  } else {
    fronts.IgnitePoint(start, wind.direction_rad);
  }
}

// The ignitions by time (a point at the ignition centre when none are given).
std::vector<IgnitionSpec> IgnitionsByTime(const FireParams& p) {
  std::vector<IgnitionSpec> out = p.farsite.ignitions;
  if (out.empty()) out.push_back({p.ignition_center_m.x(), p.ignition_center_m.y(), 0.0, 0.0, 0.0});
  std::stable_sort(out.begin(), out.end(), [](const IgnitionSpec& a, const IgnitionSpec& b) { return a.time_s < b.time_s; });
  return out;
}

// The unit direction the fire crossed cell (ix, iy) in: the arrival times' gradient (central
// differences where both neighbours burnt, one-sided where one did); zero when no neighbour
// burnt at another time.
core::Vec2 CrossingDirection(const BurntRaster& r, int ix, int iy) {
  const std::vector<double>& t = r.arrival_s();
  const auto at = [&](int jx, int jy) {
    if (jx < 0 || jx >= r.nx() || jy < 0 || jy >= r.ny()) return kInf;
    return t[static_cast<std::size_t>(jy) * static_cast<std::size_t>(r.nx()) + static_cast<std::size_t>(jx)];
  };
  const double centre = at(ix, iy);
  const auto difference = [&](double lo, double hi) {
    if (std::isfinite(lo) && std::isfinite(hi)) return (hi - lo) / 2.0;
    if (std::isfinite(hi)) return hi - centre;
    if (std::isfinite(lo)) return centre - lo;
    return 0.0;
  };
  const core::Vec2 g(difference(at(ix - 1, iy), at(ix + 1, iy)), difference(at(ix, iy - 1), at(ix, iy + 1)));
  const double norm = g.norm();
  return norm > 0.0 ? core::Vec2(g / norm) : core::Vec2::Zero();
}

// The perimeter and the raster stepped through the run, one wind period at a time.
class FarsiteRun {
 public:
  FarsiteRun(const FireParams& p, const core::Aoi& aoi)
      : p_(p), periods_(p), fronts_(aoi, SettingsOf(p.farsite)), raster_(aoi, p.cell_m),
        cell_(raster_.arrival_s().size()) {
    const FarsiteInputs& in = p.farsite.inputs;
    if (!in.landscape || !in.fuels) throw std::invalid_argument("BurnFarsite: the landscape and fuels are not loaded");
  }

  void Run(double t_end_s, FarsiteReport& report) {
    const std::vector<IgnitionSpec> ignitions = IgnitionsByTime(p_);
    std::size_t next_ignition = 0;
    for (std::size_t period = 0; period < periods_.start_s.size() && periods_.start_s[period] < t_end_s; ++period) {
      const Landscape& landscape = *p_.farsite.inputs.landscape;
      spread_ = periods_.field ? std::make_unique<LandscapeSpread>(landscape, *p_.farsite.inputs.fuels, p_.farsite,
                                                                   *periods_.field)
                               : std::make_unique<LandscapeSpread>(landscape, *p_.farsite.inputs.fuels, p_.farsite,
                                                                   periods_.wind[period]);
      double t = periods_.start_s[period];
      const double until = std::min(periods_.EndOf(period), t_end_s);
      while (t < until) {
        while (next_ignition < ignitions.size() && ignitions[next_ignition].time_s <= t) {
          const IgnitionSpec& g = ignitions[next_ignition++];
          Ignite(fronts_, g, periods_.At(period, landscape, {g.x_m, g.y_m}));  // a point starts along its cell's wind
          Rasterise(t);  // the ignition's own cells burn at once
        }
        const double next = next_ignition < ignitions.size() ? ignitions[next_ignition].time_s : kInf;
        const double h = std::min({p_.farsite.max_time_step_s, until - t, std::max(next - t, 0.0)});
        const FrontsStepReport r = fronts_.Step(*spread_, t, h, [&](double t_after) { Rasterise(t_after); });
        report.substeps += r.substeps;
        report.crossings += r.crossings;
        report.max_vertices = std::max(report.max_vertices, fronts_.vertex_count());
        t += h;
      }
    }
    report.burnt_area_m2 = fronts_.BurntArea();
  }

  BurnRaster Result(FarsiteReport& report) const {
    BurnRaster b;
    b.arrival_s.assign(raster_.arrival_s().size(), kInf);
    b.value.assign(b.arrival_s.size(), 0.0);
    for (int iy = 0; iy < raster_.ny(); ++iy) {
      for (int ix = 0; ix < raster_.nx(); ++ix) {
        const std::size_t c = static_cast<std::size_t>(iy) * static_cast<std::size_t>(raster_.nx()) + static_cast<std::size_t>(ix);
        const CellSpread& s = cell_[c];
        if (!std::isfinite(raster_.arrival_s()[c]) || !(s.ellipse.head_rate_mps > 0.0)) continue;  // no fuel to burn
        b.arrival_s[c] = raster_.arrival_s()[c];
        b.value[c] = p_.farsite.coverage_weight == CoverageWeight::kUniform ? 1.0 : Intensity(s, ix, iy);
        ++report.burnt_cells;
      }
    }
    return b;
  }

 private:
  // The cells the fronts cover now, with the conditions they burn under.
  void Rasterise(double t_s) {
    for (const int c : raster_.Update(fronts_.fronts(), t_s)) {
      const double cell = p_.cell_m;
      const int ix = c % raster_.nx(), iy = c / raster_.nx();
      cell_[static_cast<std::size_t>(c)] = spread_->CellAt({(ix + 0.5) * cell, (iy + 0.5) * cell});
    }
  }
  // Byram's intensity of the front crossing the cell: H_A times its normal rate.
  double Intensity(const CellSpread& s, int ix, int iy) const {
    core::Vec2 n = CrossingDirection(raster_, ix, iy);
    if (n.isZero()) n = core::Vec2(std::cos(s.ellipse.heading_rad), std::sin(s.ellipse.heading_rad));  // the head
    return s.heat_per_unit_area_kj_per_m2 * NormalSpreadRate_mps(s.ellipse, n);
  }

  const FireParams& p_;
  WindPeriods periods_;
  FireFronts fronts_;
  BurntRaster raster_;
  std::unique_ptr<LandscapeSpread> spread_;
  std::vector<CellSpread> cell_;  // per fire influence map cell: its conditions when it burnt
};

}  // namespace

std::vector<std::uint8_t> UnburnableCells(const FireParams& params, const core::Aoi& aoi) {
  const FarsiteInputs& in = params.farsite.inputs;
  if (!in.landscape || !in.fuels) throw std::invalid_argument("UnburnableCells: the landscape and fuels are not loaded");
  // The rate without wind is zero exactly where no wind makes a fire (R = R_0 (1 + phi_w + phi_s)).
  const LandscapeSpread calm(*in.landscape, *in.fuels, params.farsite, OpenWind{});
  const FireInfluenceMap grid(aoi, params.cell_m);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(grid.nx()) * static_cast<std::size_t>(grid.ny()), 0);
  for (int iy = 0; iy < grid.ny(); ++iy) {
    for (int ix = 0; ix < grid.nx(); ++ix) {
      out[static_cast<std::size_t>(iy) * static_cast<std::size_t>(grid.nx()) + static_cast<std::size_t>(ix)] =
          calm.At(grid.CellCentre(ix, iy), 0.0).head_rate_mps > 0.0 ? 0 : 1;
    }
  }
  return out;
}

BurnRaster BurnFarsite(const FireParams& params, const core::Aoi& aoi, int steps, double dt_s, FarsiteReport* report) {
  if (steps < 1 || !(dt_s > 0.0)) throw std::invalid_argument("BurnFarsite: need steps >= 1, dt_s > 0");
  FarsiteReport local;
  FarsiteReport& r = report ? *report : local;
  FarsiteRun run(params, aoi);
  run.Run(steps * dt_s, r);
  return run.Result(r);
}

}  // namespace firetrack::fire
