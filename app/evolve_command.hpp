#pragma once
// `firetrack evolve`: NSGA-II on an experiment's training scenarios (docs/design.md sections 11, 14).

#include <string>

#include <CLI/CLI.hpp>

namespace firetrack::app {

struct EvolveOptions {
  std::string experiment = "paper";  // embedded name or YAML file
  int generations = 0;               // 0: the experiment's
  int population = 0;                // 0: the experiment's
  long long seed = -1;               // < 0: the experiment's
  std::string dynamics;              // "kinematic" | "rigid-body"; empty: the experiment's
  std::string energy;                // "idealised" | "physical"; empty: the experiment's
  int steps = 0;                     // steps per fitness run; 0: the experiment's
  unsigned threads = 0;              // 0: one per hardware thread
  bool resume = false;
  std::string out;
};

CLI::App* AddEvolveCommand(CLI::App& app, EvolveOptions& options);
void RunEvolve(const EvolveOptions& options);

/// CLI11 check: a multiple of 4 and at least 8 (what pagmo's nsga2 accepts).
std::string CheckPopulation(std::string& value);

}  // namespace firetrack::app
