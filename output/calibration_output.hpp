#pragma once
// calibration.json, the record `firetrack calibrate` writes beside the calibrated airframe:
// what was fitted to what, how well, and how.

#include <filesystem>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "config/config_reader.hpp"
#include "optimizer/calibration.hpp"
#include "sim/pack_mass.hpp"
#include "sim/steady_flight.hpp"

namespace firetrack::output {

/// One calibration regime at the fitted values.
struct CalibrationRegimeRecord {
  std::string name;                              // "hover", "climb", "level"
  core::Vec3 setpoint_mps = core::Vec3::Zero();  // velocity setpoint, world frame [m/s]
  double target_w = 0.0;                         // [W]
  double achieved_w = 0.0;                       // mean electrical power measured in Bullet [W]
  double residual = 0.0;                         // (achieved - target) / target [-]
  double model_w = 0.0;                          // the analytic steady-flight power [W]
  core::Vec3 mean_velocity_mps = core::Vec3::Zero();  // flown, mean over the window [m/s]
  double mean_tilt_deg = 0.0;                    // [deg]
  double mean_rotor_speed_rad_s = 0.0;           // [rad/s]
};

/// One fitted parameter.
struct CalibrationParameterRecord {
  std::string name;        // the key path calibration.free lists, "body.mass_kg"
  std::string key;         // the airframe YAML key written, the same path
  double before = 0.0;     // value in the input airframe
  double model_fit = 0.0;  // where the analytic model alone put it (the flights' start)
  double after = 0.0;      // the calibrated value
};

struct CalibrationRecord {
  std::string mode = "fit";  // "fit", or "check" (--check: the airframe flown as it is, nothing fitted or written)
  std::string airframe_in;   // the --airframe argument's file label
  std::string airframe_out;  // path written; empty for a check
  double physics_hz = 0.0;   // [Hz]
  double settle_s = 0.0;     // [s]
  double window_s = 0.0;     // [s]
  double tolerance = 0.0;    // the fit's stop criterion on |residual| [-]
  std::vector<CalibrationRegimeRecord> regimes;
  std::vector<CalibrationParameterRecord> parameters;
  int model_iterations = 0;  // Levenberg-Marquardt iterations on the analytic model
  int iterations = 0;        // Levenberg-Marquardt iterations on the flights
  int flights = 0;           // steady flights flown by the fit (each regime counts once)
  sim::PackMass pack;        // the implied pack mass of the calibrated (or checked) airframe
  std::vector<std::string> warnings;  // a heavy pack's (sim::PackMassWarning)
  double wall_time_s = 0.0;  // [s]
};

/// calibration.json text: mode, airframe_in/out (null for a check), physics_hz, settle_s,
/// window_s, tolerance, targets / achieved / residuals / model_w (objects keyed by regime),
/// regimes (details), parameters (name, key, before, model_fit, after), fitted (name ->
/// value), iterations, model_iterations, flights, pack (stored_energy_j,
/// specific_energy_wh_per_kg, specific_energy_assumed, coupled, pack_mass_kg,
/// take_off_mass_kg, pack_share), warnings (a list of strings), wall_time_s.
std::string CalibrationJson(const CalibrationRecord& record);

/// Everything a finished calibration leaves for its outputs.
struct CalibrationOutcome {
  const config::AirframeSource* source = nullptr;               // the input airframe's text and label
  std::vector<std::string> free;                        // the fitted keys (airframe key paths)
  sim::SteadyFlightSettings settings;                   // how the flights were flown
  const optimizer::CalibrationProblem* problem = nullptr;
  optimizer::CalibrationOptions options;
  const optimizer::CalibrationFit* fit = nullptr;       // nullptr for a check (nothing fitted)
  std::vector<sim::SteadyFlightResult> flights;         // the calibrated airframe's regimes, flown again
  std::vector<double> model_w;                          // its analytic steady-flight powers [W]
  sim::PackMass pack;                                   // its implied pack mass
  double wall_time_s = 0.0;
};

/// Writes the calibrated airframe to `out` (the input's text with only the fitted values
/// changed and one comment line; it must read back, else core::RunError) and `report`
/// (calibration.json), creating their directories; returns the record written. The files
/// are written to `write_out` and `write_report` instead when given (a staging directory,
/// output/staged_output.hpp); the record still names `out`.
CalibrationRecord WriteCalibration(const CalibrationOutcome& outcome, const std::filesystem::path& out,
                                   const std::filesystem::path& report, const std::filesystem::path& write_out = {},
                                   const std::filesystem::path& write_report = {});

/// The record of a check (`firetrack calibrate --check`: outcome.fit is nullptr, mode
/// "check", no parameters; outcome.problem gives the regimes and targets), written as
/// calibration.json to `write_report` unless it is empty; returns the record.
CalibrationRecord WriteCalibrationCheck(const CalibrationOutcome& outcome, const std::filesystem::path& write_report);

}  // namespace firetrack::output
