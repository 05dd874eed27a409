#pragma once
// `firetrack calibrate`: fits an airframe's free parameters so that its steady hover, climb
// and level-flight power in Bullet hit the calibration targets (docs/design.md section 9), and
// writes the calibrated airframe and calibration.json; reports the airframe's implied pack
// mass and warns when the pack outweighs 80 % of the take-off mass (sim/pack_mass.hpp).
// `--check` flies the three regimes of the airframe as it is and fits nothing.

#include <string>

#include <CLI/CLI.hpp>

namespace firetrack::app {

struct CalibrateOptions {
  std::string airframe = "paper-quad";  // name of an embedded airframe or a path
  std::string out;                      // calibrated airframe YAML to write
  std::string report;                   // calibration.json path; empty: beside `out`
  double physics_hz = 400.0;            // physics rate of the flights [Hz]
  unsigned threads = 0;                 // flights in parallel; 0: one per hardware thread
  bool check = false;                   // fly the regimes of the airframe as it is; fit and write nothing
};

/// Registers the subcommand and its options on `app`; returns it.
CLI::App* AddCalibrateCommand(CLI::App& app, CalibrateOptions& options);

/// Runs it. Throws core::InputError (exit 2) and core::RunError (exit 1).
void RunCalibrate(const CalibrateOptions& options);

}  // namespace firetrack::app
