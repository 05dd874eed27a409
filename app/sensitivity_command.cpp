#include "app/sensitivity_command.hpp"

#include <filesystem>
#include <iostream>

#include "app/cli_checks.hpp"
#include "app/study.hpp"
#include "core/error.hpp"
#include "output/output_paths.hpp"
#include "config/study_schema.hpp"
#include "config/config_reader.hpp"

namespace firetrack::app {

namespace {

// An override for a method the study does not use is refused: it would change nothing.
void RequireMethod(const config::StudyConfig& s, config::StudyMethod method, const char* option) {
  if (s.method != method) {
    throw core::InputError("", 0, option,
                           std::string("applies to method ") + config::StudyMethodName(method) + "; study " + s.name +
                               " (" + s.source + ") uses method " + config::StudyMethodName(s.method));
  }
}

}  // namespace

CLI::App* AddSensitivityCommand(CLI::App& app, SensitivityOptions& o) {
  CLI::App* cmd = app.add_subcommand("sensitivity", "Run a sensitivity study (Morris, Sobol or one-at-a-time)");
  cmd->add_option("--study", o.study, "Study name (models/studies: gains-morris, ...) or YAML file")->required()->check(NonEmpty());
  cmd->add_option("--out", o.out, "Output directory (created if missing)")->required();
  cmd->add_option("--threads", o.threads, "Run threads (default: one per core)")->check(ThreadCount());
  cmd->add_flag("--resume", o.resume, "Continue from the checkpoint in --out");
  cmd->add_option("--trajectories", o.trajectories, "Morris trajectories (default: the study's)")
      ->check(IntegerIn(2, 100000));
  cmd->add_option("--base-samples", o.base_samples, "Sobol base samples N (default: the study's)")
      ->check(IntegerIn(2, 1000000));
  cmd->add_option("--points", o.points, "OAT values per parameter (default: the study's)")->check(IntegerIn(2, 10000));
  cmd->add_option("--steps", o.steps, "Steps per run (default: the study's)")->check(IntegerIn(1, 1000000));
  cmd->add_option("--replicates", o.replicates, "Runs per scenario and point (default: the study's)")
      ->check(IntegerIn(1, 1000));
  return cmd;
}

void RunSensitivity(const SensitivityOptions& o) {
  config::StudyConfig s = config::ReadStudy(o.study);
  output::PathPlan paths;
  paths.Input(o.study, "--study");
  paths.OutputDirectory(o.out, "--out", output::written::kSensitivity);
  paths.Check();
  if (o.trajectories > 0) {
    RequireMethod(s, config::StudyMethod::kMorris, "--trajectories");
    s.morris.trajectories = o.trajectories;
  }
  if (o.base_samples > 0) {
    RequireMethod(s, config::StudyMethod::kSobol, "--base-samples");
    s.sobol.base_samples = o.base_samples;
  }
  if (o.points > 0) {
    RequireMethod(s, config::StudyMethod::kOat, "--points");
    s.oat.points = o.points;
  }
  if (s.model == config::StudyModel::kIshigami && (o.steps > 0 || o.replicates > 0)) {
    throw core::InputError("", 0, o.steps > 0 ? "--steps" : "--replicates",
                           "model ishigami runs no simulation, so it has no steps or replicates");
  }
  if (o.steps > 0) s.steps = o.steps;
  if (o.replicates > 0) s.replicates = o.replicates;
  // Sizes that drive allocation, checked before anything is built (the file's keys as
  // --trajectories, --base-samples, --points and --replicates left them).
  if (const config::StudySize size = config::StudySizeOf(s); !size.problem.empty()) {
    throw core::InputError(s.source, 0, size.key, size.problem);
  }
  const std::filesystem::path out(o.out);
  const StudySummary r = RunStudy(s, o.threads, o.resume, out, "sensitivity");
  std::cerr << "sensitivity: " << s.name << ", " << config::StudyMethodName(s.method) << ", " << r.rows << " points ("
            << r.rows_resumed << " from the checkpoint), " << r.runs << " runs in " << r.wall_s << " s; wrote "
            << out.string() << "\n";
}

}  // namespace firetrack::app
