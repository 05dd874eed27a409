#pragma once
// `firetrack sensitivity`: a sensitivity study (docs/design.md section 17; docs/sensitivity.md).

#include <string>

#include <CLI/CLI.hpp>

namespace firetrack::app {

struct SensitivityOptions {
  std::string study;     // a study name (models/studies) or file
  std::string out;
  unsigned threads = 0;  // 0: one per core
  bool resume = false;
  int trajectories = 0;  // > 0: replaces morris.trajectories
  int base_samples = 0;  // > 0: replaces sobol.base_samples
  int points = 0;        // > 0: replaces oat.points
  int steps = 0;         // > 0: replaces the study's steps
  int replicates = 0;    // > 0: replaces the study's replicates
};

CLI::App* AddSensitivityCommand(CLI::App& app, SensitivityOptions& options);

/// Reads the study, applies the overrides (core::InputError for one the method does not
/// take), runs it and reports on stderr.
void RunSensitivity(const SensitivityOptions& options);

}  // namespace firetrack::app
