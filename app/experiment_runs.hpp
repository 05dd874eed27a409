#pragma once
// What evolve, evaluate and reproduce share: scenarios as an experiment runs them, the
// fitness of a chromosome, the evolution loop with checkpoints, and batches of evaluations.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/potential_field_params.hpp"
#include "core/gains.hpp"
#include "io/evolution_output.hpp"
#include "io/experiment_config.hpp"
#include "sim/evaluation.hpp"
#include "sim/flight_model.hpp"
#include "sim/simulation.hpp"
#include "sim/metrics.hpp"
#include "sim/scenario.hpp"

namespace firetrack::app {

/// A scenario file (name or path) with the fleet size and run length replaced.
sim::Scenario ExperimentScenario(const std::string& name_or_path, int uav_count, int steps, double dt_s);

/// The scenario set of `names` under an experiment's fleet size and run length.
std::shared_ptr<const sim::ScenarioSet> BuildScenarioSet(const std::vector<std::string>& names,
                                                         const io::ExperimentConfig& experiment);

struct EvolveSettings {
  io::ExperimentConfig experiment;  // scenarios, fleet, optimizer settings
  unsigned threads = 0;             // evaluator threads, 0 = one per hardware thread
  bool resume = false;              // continue from the checkpoint in the output directory
  std::string label = "evolve";     // prefix of progress lines
};

struct EvolutionOutcome {
  std::vector<io::Individual> population;    // the last generation
  std::vector<io::Individual> front;         // its non-dominated members, ascending FC
  int balanced = -1;                         // index into front
  std::vector<io::GenerationRow> generations;
  double fire_history_s = 0.0;               // building the training fires
  double evolution_s = 0.0;                  // this invocation's evaluations and bookkeeping
  std::uint64_t evaluations = 0;
};

/// Runs (or resumes) NSGA-II on the experiment's training scenarios and writes
/// generations.csv, front.csv, population.csv, balanced.yaml, front.png/.svg and
/// checkpoint.txt into `out` (created if missing). Progress goes to stderr.
/// Throws core::InputError for a checkpoint that is missing or belongs to another run.
EvolutionOutcome RunEvolution(const EvolveSettings& settings, const std::filesystem::path& out);

/// One run of an evaluation batch.
struct EvaluationJob {
  std::size_t scenario = 0;       // index into the set
  int uav_count = 15;
  core::Gains gains;
  std::string gains_label;        // for tables: "balanced", "hand-tuned", a file name
  std::optional<control::BoundaryTarget> boundary_target;  // unset: the scenario's own
  bool record_tracks = false;     // keep the tracks (for a figure)
  sim::FlightModel flight = {};   // kinematic, or rigid body with an airframe
};

struct EvaluationOutcome {
  sim::RunMetrics metrics;
  std::vector<std::vector<core::Vec2>> tracks;
  sim::FleetEnergySeries fleet_energy;  // per step (for energy.png)
  std::string failure;            // non-empty if the run stopped with a RunError
};

/// Runs every job on `threads` threads (0: one per hardware thread); results by index.
/// With `progress_label` set, each finished rigid-body run is reported on stderr.
std::vector<EvaluationOutcome> RunEvaluations(const sim::ScenarioSet& set,
                                              const std::vector<EvaluationJob>& jobs, unsigned threads,
                                              const std::string& progress_label = "");

/// The scenario a job runs (the set's, with the job's fleet size and boundary target).
sim::Scenario JobScenario(const sim::ScenarioSet& set, const EvaluationJob& job);

/// Writes evaluation.csv: scenario, uav_count, dynamics, energy_model, coverage_final,
/// coverage_mean, energy_remaining, collisions, crashed, then coverage_points_final,
/// min_separation_m, boundary_target, set, gains, failure, tracking_error_mps,
/// max_tilt_deg, physics_hz, airframe.
void WriteEvaluationCsv(const std::filesystem::path& path, const sim::ScenarioSet& set,
                        const std::vector<EvaluationJob>& jobs,
                        const std::vector<EvaluationOutcome>& outcomes,
                        const std::vector<std::string>& set_labels);

}  // namespace firetrack::app
