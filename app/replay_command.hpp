#pragma once
// `firetrack replay RUN_DIR`: rebuilds replay.html (docs/design.md section 18) from a run directory's
// metrics.json and trajectory.csv and the scenario metrics.json names, for runs made with
// --no-replay or by older versions.

#include <string>

#include <CLI/CLI.hpp>

namespace firetrack::app {

struct ReplayOptions {
  std::string run_dir;   // a directory `firetrack simulate --out` wrote
  std::string scenario;  // empty: the scenario metrics.json names (an embedded name)
  int stride = 0;        // boundary points every N steps; 0: the size rule's
  std::string out;       // empty: RUN_DIR/replay.html
};

/// --replay-stride (replay, simulate).
CLI::Option* AddReplayStrideOption(CLI::App& cmd, int& stride);
/// --no-replay and --replay-stride (simulate).
void AddReplayOptions(CLI::App& cmd, bool& no_replay, int& stride);

/// Registers the subcommand and its options on `app`; returns it.
CLI::App* AddReplayCommand(CLI::App& app, ReplayOptions& options);

/// Runs it. Throws core::InputError (exit 2) for a run directory it cannot read, or one whose
/// scenario does not reproduce the recorded coverage.
void RunReplay(const ReplayOptions& options);

}  // namespace firetrack::app
