#pragma once
// `firetrack evaluate`: one gains file on named scenarios or an experiment's train and test
// sets, any fleet size (docs/design.md section 14).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/flight_options.hpp"

namespace firetrack::app {

struct EvaluateOptions {
  std::string gains;
  std::vector<std::string> scenarios;  // or
  std::string experiment;
  int uavs = 0;                        // 0: the experiment's or the scenario's
  int steps = 0;                       // 0: likewise
  std::string boundary_target;         // "", "nearest" or "centroid"
  unsigned threads = 0;
  FlightOptions flight;                // --dynamics, --airframe, --physics-hz
  std::string out;
};

CLI::App* AddEvaluateCommand(CLI::App& app, EvaluateOptions& options);
void RunEvaluate(const EvaluateOptions& options);

}  // namespace firetrack::app
