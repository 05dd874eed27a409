#include "energy/battery_params.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "core/param_table.hpp"

namespace firetrack::energy {
namespace {

constexpr double kSecondsPerHour = 3600.0;  // [s/h]: 1 Ah = 3600 C
constexpr double kMaxSeriesCells = 100;      // a sanity bound, far above any UAV pack [-]

// Pack-level specific energy bounds [Wh/kg]: below lead-acid's ~35 (a value in kWh/kg,
// 0.17, is refused) and above any rechargeable lithium pack's (~250 for Li-ion, ~500 for
// lithium-sulphur cells).
constexpr double kMinSpecificEnergy_wh_per_kg = 10.0;
constexpr double kMaxSpecificEnergy_wh_per_kg = 1000.0;

constexpr std::size_t kMinOcvPoints = 2;     // table rows
constexpr std::size_t kMaxOcvPoints = 1000;  // table rows

std::string Number(double x) { return core::FormatNumber(x); }

// Every point's SoC in [0, 1] and volts in [0.1, 10].
core::Verdict OcvPointRanges(const BatteryParams& p) {
  for (std::size_t k = 0; k < p.ocv_curve.size(); ++k) {
    const OcvPoint& point = p.ocv_curve[k];
    const std::string key = "battery.ocv_curve[" + std::to_string(k) + "]";
    if (!core::Closed(0, 1).Contains(point.soc)) {
      return core::ParamVerdict{{"battery.ocv_curve"}, key + " soc must be in [0, 1], got " + Number(point.soc)};
    }
    if (!core::Closed(0.1, 10).Contains(point.cell_v)) {
      return core::ParamVerdict{{"battery.ocv_curve"}, key + " cell_v must be in [0.1, 10], got " + Number(point.cell_v)};
    }
  }
  return std::nullopt;
}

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

const core::ParamTable<BatteryParams>& BatteryParamTable() {
  static const core::ParamTable<BatteryParams> table = [] {
    using core::Closed, core::OpenClosed, core::ClosedOpen;
    using P = BatteryParams;
    core::ParamTable<P> t("battery");
    t.Integer("series_cells", &P::series_cells, Closed(1, kMaxSeriesCells), "cells in series");
    t.Real("capacity_ah", &P::capacity_ah, "Ah", Closed(0.001, 1e6),
           "Q; with the default OCV table the pack stores 1 MJ");
    t.Real("r0_ohm", &P::r0_ohm, "ohm", Closed(0, 100), "series resistance of the pack");
    t.Real("r1_ohm", &P::r1_ohm, "ohm", Closed(0, 100), "RC-pair resistance of the pack (0: no RC pair)");
    t.Real("c1_f", &P::c1_f, "F", Closed(0, 1e9), "RC-pair capacitance (tau = R1 C1 = 45 s)")
        .Note("> 0 when `r1_ohm` > 0");
    t.Real("cutoff_cell_v", &P::cutoff_cell_v, "V", Closed(0.1, 10),
           "the pack is empty when the loaded cell voltage falls to this");
    t.Real("soc_floor", &P::soc_floor, "-", ClosedOpen(0, 1), "the pack is empty below this state of charge")
        .Note("below `initial_soc`");
    t.Real("initial_soc", &P::initial_soc, "-", Closed(0.001, 1), "state of charge at the start");
    t.Real("specific_energy_wh_per_kg", &P::specific_energy_wh_per_kg, "Wh/kg",
           Closed(kMinSpecificEnergy_wh_per_kg, kMaxSpecificEnergy_wh_per_kg),
           "pack-level specific energy: the pack weighs its stored energy over this; needed with "
           "`body.dry_mass_kg` (docs/model.md, \"Pack mass\")")
        .Optional();
    t.Custom("ocv_curve", "-, V",
             std::to_string(kMinOcvPoints) + " to " + std::to_string(kMaxOcvPoints) +
                 " pairs `[soc, cell_v]`, soc in [0, 1], cell_v in [0.1, 10]",
             "open-circuit voltage of one cell, piecewise linear; soc must run from 0 to 1, strictly increasing, "
             "volts non-decreasing",
             [](const P& p) { return "AMPOW's LiPo chart, " + std::to_string(p.ocv_curve.size()) + " points"; },
             OcvPointRanges);
    t.AddCheck(BatteryParamsVerdict);
    return t;
  }();
  return table;
}

core::Verdict BatteryParamsVerdict(const BatteryParams& p) {
  const auto fail = [](std::vector<std::string> keys, std::string message) {
    return core::Verdict(core::ParamVerdict{std::move(keys), std::move(message)});
  };
  const auto& curve = p.ocv_curve;
  if (curve.size() < kMinOcvPoints || curve.size() > kMaxOcvPoints) {
    return fail({"battery.ocv_curve"}, "battery.ocv_curve needs " + std::to_string(kMinOcvPoints) + " to " +
                                           std::to_string(kMaxOcvPoints) + " points, got " +
                                           std::to_string(curve.size()));
  }
  if (curve.front().soc != 0.0 || curve.back().soc != 1.0) {
    return fail({"battery.ocv_curve"}, "battery.ocv_curve must run from soc 0 to soc 1, got " +
                                           Number(curve.front().soc) + " to " + Number(curve.back().soc));
  }
  for (std::size_t k = 1; k < curve.size(); ++k) {
    if (!(curve[k].soc > curve[k - 1].soc)) {
      return fail({"battery.ocv_curve"}, "battery.ocv_curve soc must increase strictly, got " +
                                             Number(curve[k].soc) + " after " + Number(curve[k - 1].soc));
    }
    if (curve[k].cell_v < curve[k - 1].cell_v) {
      return fail({"battery.ocv_curve"}, "battery.ocv_curve volts must not decrease with soc, got " +
                                             Number(curve[k].cell_v) + " after " + Number(curve[k - 1].cell_v));
    }
  }
  if (!(p.soc_floor < p.initial_soc)) {
    return fail({"battery.soc_floor", "battery.initial_soc"}, "need battery.soc_floor < battery.initial_soc, got " +
                                                                  Number(p.soc_floor) + " and " +
                                                                  Number(p.initial_soc));
  }
  if (p.r1_ohm > 0.0 && !(p.c1_f > 0.0)) {
    return fail({"battery.r1_ohm", "battery.c1_f"},
                "battery.c1_f must be > 0 when battery.r1_ohm > 0, got " + Number(p.c1_f));
  }
  return std::nullopt;
}

void ValidateBatteryParams(const BatteryParams& p) { BatteryParamTable().Validate(p, "BatteryParams"); }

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

double PackMass_kg(const BatteryParams& params, double specific_energy_wh_per_kg) {
  return StoredEnergy_j(params) / (kSecondsPerHour * specific_energy_wh_per_kg);
}

}  // namespace firetrack::energy
