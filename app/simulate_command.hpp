#pragma once
// `firetrack simulate`: one scenario, one gains file, one fleet (docs/design.md sections 13-14).

#include <string>

#include <CLI/CLI.hpp>

#include "app/flight_options.hpp"

namespace firetrack::app {

struct SimulateOptions {
  std::string scenario;              // name of an embedded scenario or a path
  std::string gains;                 // name of an embedded gains file or a path
  int uavs = 0;                      // 0: the scenario's own count
  int steps = 0;                     // 0: the scenario's own count
  int replicate = 0;                 // --replicate: > 0 jitters the launch, as reproduce's replicates
  FlightOptions flight;               // --dynamics, --airframe, --physics-hz, --energy
  bool no_replay = false;            // --no-replay: write no replay.html
  int replay_stride = 0;             // --replay-stride: boundary points every N steps; 0: automatic
  std::string out;
};

/// Registers the subcommand and its options on `app`; returns it.
CLI::App* AddSimulateCommand(CLI::App& app, SimulateOptions& options);

/// Runs it. Throws core::InputError (exit 2) and core::RunError (exit 1).
void RunSimulate(const SimulateOptions& options);

}  // namespace firetrack::app
