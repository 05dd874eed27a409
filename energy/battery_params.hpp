#pragma once
// Parameters of the battery equivalent-circuit model (docs/design.md section 9): a pack of
// `series_cells` identical LiPo cells with an open-circuit voltage OCV(SoC) per cell, a
// series resistance R0 and one RC pair (R1 || C1) for the pack. Defaults: a 6S ~12 Ah
// LiPo that stores 1 MJ, the paper's initial energy per UAV.
//
// Default OCV curve, per cell: the widely copied rested-voltage LiPo chart of AMPOW,
// "LiPo Voltage Chart" (https://blog.ampow.com/lipo-voltage-chart/, 1S column: 4.20 V at
// 100 % down to 3.27 V at 0 %, every 5 % of SoC), taken as a piecewise-linear table. Its
// 0 % point lies above the 3.0 V cut-off, so at moderate load the SoC floor, not the
// cut-off, ends a flight and the stored 1 MJ (less the resistive losses) is usable.
//
// Stored energy of the default pack (exact for the piecewise-linear table):
//   integral of OCV_cell over SoC in [0, 1] = 3.85825 V (trapezoids of 0.05 SoC),
//   E = 3600 s/h x Q x 6 x 3.85825 V = 1 MJ  =>  Q = 1e6 J / 83338.2 J/Ah = 11.99929924 Ah.
//
// Pack mass: `specific_energy_wh_per_kg` (optional) gives the pack's mass as its stored
// energy over it (PackMass_kg); with an airframe's body.dry_mass_kg it sets the take-off
// mass (sim::ResolvePackMass; docs/model.md, "Pack mass").
//
// R0, R1, C1 are chosen, not fitted to a particular pack: a few mOhm per cell of series
// resistance (3 mOhm, 18 mOhm for the pack) is what chargers report for LiPo packs of this
// size, and one RC pair of 2 mOhm per cell with a time constant of 45 s stands for the
// slow polarisation that one-RC fits of LiPo pulse tests show (tens of seconds).

#include <vector>

#include "core/param_table_fwd.hpp"

namespace firetrack::energy {

/// One point of the open-circuit-voltage table of a cell.
struct OcvPoint {
  double soc;     // state of charge [-], [0, 1]
  double cell_v;  // open-circuit voltage of one cell at that SoC [V]
};

struct BatteryParams {
  int series_cells = 6;                    // cells in series [-], [1, 100]; a 6S pack
  double capacity_ah = 11.99929924092433;  // Q [Ah], (0, 1e6]; makes StoredEnergy_j = 1e6 J with the table below
  double r0_ohm = 0.018;                   // series resistance of the pack [ohm], [0, 100]; 6 x 3 mOhm
  double r1_ohm = 0.012;                   // RC-pair resistance of the pack [ohm], [0, 100] (0: no RC pair); 6 x 2 mOhm
  double c1_f = 3750.0;                    // RC-pair capacitance of the pack [F], [0, 1e9], > 0 if r1_ohm > 0; tau = R1 C1 = 45 s
  // OCV of one cell against SoC [V], piecewise linear: 2 to 1000 points, SoC from 0 to 1
  // strictly increasing, volts in (0, 10] and non-decreasing (AMPOW chart, see above).
  std::vector<OcvPoint> ocv_curve = {
      {0.00, 3.27}, {0.05, 3.61}, {0.10, 3.69}, {0.15, 3.71}, {0.20, 3.73}, {0.25, 3.75},
      {0.30, 3.77}, {0.35, 3.79}, {0.40, 3.80}, {0.45, 3.82}, {0.50, 3.84}, {0.55, 3.85},
      {0.60, 3.87}, {0.65, 3.91}, {0.70, 3.95}, {0.75, 3.98}, {0.80, 4.02}, {0.85, 4.08},
      {0.90, 4.11}, {0.95, 4.15}, {1.00, 4.20}};
  double soc_floor = 0.0;                  // empty below this SoC [-], [0, 1), below initial_soc; 0: the whole 1 MJ is usable
  double cutoff_cell_v = 3.0;              // empty when the loaded cell voltage falls to this [V], (0, 10]; LiPo minimum
  double initial_soc = 1.0;                // SoC at the start [-], (0, 1]; a full pack
  double specific_energy_wh_per_kg = 0.0;  // pack-level stored energy per pack mass [Wh/kg], [10, 1000]; 0: not given
};

/// The airframe file's battery keys (energy/battery_params.cpp); its checks between keys
/// are BatteryParamsVerdict's.
const core::ParamTable<BatteryParams>& BatteryParamTable();

/// The pack's checks between keys: the OCV table's shape (from SoC 0 to 1, SoC strictly
/// increasing, volts non-decreasing), soc_floor < initial_soc, c1_f > 0 when r1_ohm > 0.
core::Verdict BatteryParamsVerdict(const BatteryParams& params);

/// Throws std::invalid_argument, naming the key, its range and the value, if a key is out
/// of range or a check between keys fails (BatteryParamTable().Validate).
void ValidateBatteryParams(const BatteryParams& params);

/// Open-circuit voltage of one cell at `soc` [V]: linear between table points, the end
/// values outside [0, 1].
double CellOpenCircuitVoltage_v(const BatteryParams& params, double soc);

/// Open-circuit voltage of the pack at `soc` [V]: series_cells x the cell OCV.
double OpenCircuitVoltage_v(const BatteryParams& params, double soc);

/// Energy the pack stores between SoC 0 and `soc` in [0, 1] [J]:
/// 3600 Q x series_cells x integral of OCV_cell over [0, soc] (exact for the table).
double StoredEnergy_j(const BatteryParams& params, double soc);

/// Energy a full pack stores [J]: StoredEnergy_j(params, 1.0); 1e6 J by default.
double StoredEnergy_j(const BatteryParams& params);

/// Mass of the full pack at a pack-level specific energy > 0 [kg]:
/// StoredEnergy_j(params) / (3600 s/h x specific_energy_wh_per_kg).
double PackMass_kg(const BatteryParams& params, double specific_energy_wh_per_kg);

}  // namespace firetrack::energy
