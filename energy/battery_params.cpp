#include "energy/battery_params.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace firetrack::energy {
namespace {

constexpr double kSecondsPerHour = 3600.0;  // [s/h]: 1 Ah = 3600 C
constexpr int kMaxSeriesCells = 100;         // a sanity bound, far above any UAV pack [-]

[[noreturn]] void Fail(const std::string& what) {
  throw std::invalid_argument("BatteryParams: " + what);
}

std::string Str(double x) { return std::to_string(x); }

// Index k of the table segment [k, k + 1] that holds `soc` (first or last outside the table).
std::size_t Segment(const std::vector<OcvPoint>& curve, double soc) {
  // The last k <= size - 2 with soc <= curve[k + 1].soc failing for all before it: binary
  // search (the right-hand side of the battery ODE calls this several times per CVODE step).
  const auto first_above = std::partition_point(curve.begin() + 1, curve.end() - 1,
                                                [soc](const OcvPoint& p) { return soc > p.soc; });
  return static_cast<std::size_t>(first_above - curve.begin()) - 1;
}

// Linear interpolation on segment k.
double Interpolate(const std::vector<OcvPoint>& curve, std::size_t k, double soc) {
  const OcvPoint& lo = curve[k];
  const OcvPoint& hi = curve[k + 1];
  return lo.cell_v + (hi.cell_v - lo.cell_v) * (soc - lo.soc) / (hi.soc - lo.soc);
}

}  // namespace

void ValidateBatteryParams(const BatteryParams& p) {
  if (p.series_cells < 1 || p.series_cells > kMaxSeriesCells)
    Fail("series_cells must be in [1, 100], got " + std::to_string(p.series_cells));
  if (!(p.capacity_ah > 0.0) || !std::isfinite(p.capacity_ah))
    Fail("capacity_ah must be finite and > 0, got " + Str(p.capacity_ah));
  if (!(p.r0_ohm >= 0.0) || !std::isfinite(p.r0_ohm))
    Fail("r0_ohm must be finite and >= 0, got " + Str(p.r0_ohm));
  if (!(p.r1_ohm >= 0.0) || !std::isfinite(p.r1_ohm))
    Fail("r1_ohm must be finite and >= 0, got " + Str(p.r1_ohm));
  if (p.r1_ohm > 0.0 && (!(p.c1_f > 0.0) || !std::isfinite(p.c1_f)))
    Fail("c1_f must be finite and > 0 when r1_ohm > 0, got " + Str(p.c1_f));
  const auto& curve = p.ocv_curve;
  if (curve.size() < 2) Fail("ocv_curve needs at least 2 points, got " + std::to_string(curve.size()));
  if (curve.front().soc != 0.0 || curve.back().soc != 1.0)
    Fail("ocv_curve must run from soc 0 to soc 1, got " + Str(curve.front().soc) + " to " +
         Str(curve.back().soc));
  for (std::size_t k = 0; k < curve.size(); ++k) {
    if (!(curve[k].cell_v > 0.0) || !std::isfinite(curve[k].cell_v))
      Fail("ocv_curve volts must be finite and > 0, got " + Str(curve[k].cell_v) + " at point " +
           std::to_string(k));
    if (k > 0 && !(curve[k].soc > curve[k - 1].soc))
      Fail("ocv_curve soc must increase strictly, got " + Str(curve[k].soc) + " after " +
           Str(curve[k - 1].soc));
    if (k > 0 && curve[k].cell_v < curve[k - 1].cell_v)
      Fail("ocv_curve volts must not decrease with soc, got " + Str(curve[k].cell_v) + " after " +
           Str(curve[k - 1].cell_v));
  }
  if (!(p.initial_soc > 0.0 && p.initial_soc <= 1.0))
    Fail("initial_soc must be in (0, 1], got " + Str(p.initial_soc));
  if (!(p.soc_floor >= 0.0 && p.soc_floor < p.initial_soc))
    Fail("soc_floor must be in [0, initial_soc), got " + Str(p.soc_floor));
  if (!(p.cutoff_cell_v > 0.0) || !std::isfinite(p.cutoff_cell_v))
    Fail("cutoff_cell_v must be finite and > 0, got " + Str(p.cutoff_cell_v));
}

double CellOpenCircuitVoltage_v(const BatteryParams& params, double soc) {
  const auto& curve = params.ocv_curve;
  if (soc <= curve.front().soc) return curve.front().cell_v;
  if (soc >= curve.back().soc) return curve.back().cell_v;
  return Interpolate(curve, Segment(curve, soc), soc);
}

double OpenCircuitVoltage_v(const BatteryParams& params, double soc) {
  return params.series_cells * CellOpenCircuitVoltage_v(params, soc);
}

double StoredEnergy_j(const BatteryParams& params, double soc) {
  const auto& curve = params.ocv_curve;
  // Trapezoids over the whole segments below soc, then the part of the segment holding it.
  double integral_v = 0.0;  // integral of OCV_cell over [0, soc] [V]
  for (std::size_t k = 0; k + 1 < curve.size(); ++k) {
    const OcvPoint& lo = curve[k];
    const OcvPoint& hi = curve[k + 1];
    if (soc <= lo.soc) break;
    const double top = std::min(soc, hi.soc);
    const double v_top = top == hi.soc ? hi.cell_v : Interpolate(curve, k, top);
    integral_v += 0.5 * (top - lo.soc) * (lo.cell_v + v_top);
  }
  return kSecondsPerHour * params.capacity_ah * params.series_cells * integral_v;
}

double StoredEnergy_j(const BatteryParams& params) { return StoredEnergy_j(params, 1.0); }

}  // namespace firetrack::energy
