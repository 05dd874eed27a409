#pragma once
// `firetrack reproduce`: the paper's whole experiment (section V) and a report that sets
// our numbers beside the paper's (docs/design.md section 14).

#include <string>

#include <CLI/CLI.hpp>

namespace firetrack::app {

struct ReproduceOptions {
  std::string experiment = "paper";  // embedded name or YAML file
  unsigned threads = 0;              // 0: one per hardware thread
  std::string out = "out/reproduce";
  bool kinematic_only = false;       // skip the rigid-body comparison of idealised and physical energy
  bool no_replay = false;            // write no figures/replay-*.html
  int replicates = 5;                // launch-jitter replicates of each kinematic run, [1, 100]
  int rigid_body_replicates = 1;     // and of each rigid-body run, [1, 100]
};

CLI::App* AddReproduceCommand(CLI::App& app, ReproduceOptions& options);
void RunReproduce(const ReproduceOptions& options);

}  // namespace firetrack::app
