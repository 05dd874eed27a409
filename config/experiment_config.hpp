#pragma once
// The experiment file's content (models/experiments/*.yaml): which scenarios to train and
// test on, the fleet and run length applied to all of them, and the NSGA-II settings.
// Plain data. Keys, units and ranges: config/experiment_schema.hpp (docs/configuration.md).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "optimizer/nsga2_settings.hpp"
#include "sim/model_kinds.hpp"
#include "sim/scenario.hpp"

namespace firetrack::config {

/// The experiment file's `optimizer:` section: NSGA-II's own settings (optimizer/'s struct and
/// table, not a copy), how many generations, and the warm starts.
struct OptimizerSection {
  optimizer::Nsga2Settings nsga2;  // population, crossover_probability, mutation_probability, eta_c, eta_m, seed
  int generations = 20;            // generations evolved, [1, 100000] (Table I: 20)
  // Gains files (names or paths) placed in the initial population in place of as many
  // random individuals; at most population - 1. The paper says nothing of its initial
  // population. Default none: all random.
  std::vector<std::string> initial_gains;
  // Each initial gains set enters again once per scale, with its horizontal field
  // coefficients c1..c8 multiplied by the scale (the altitude pair c9, c10 and every exponent
  // kept): the same horizontal equilibria, a softer (< 1) or stiffer field. Random gains in
  // the +-5e5 box and NSGA-II's mutations almost never move along that direction, which is
  // the one the physical energy objective rewards (docs/optimizer.md). Each scale in
  // (0, 100]; default none.
  std::vector<double> initial_field_scales;
};

/// One experiment: train on some scenarios, test on others (paper section V).
/// `uav_count`, `steps` and `dt_s` replace the scenario files' own values in every run.
struct ExperimentConfig {
  std::string name = "paper";           // label for reports, non-empty
  int uav_count = 15;                   // UAVs per run, [1, 200] (Table I: 15)
  int steps = 6000;                     // high-level steps per run, [1, 1e6] (paper: 6000)
  double dt_s = 1.0;                    // high-level step [s], (0, 60] (paper: 1 s)
  std::vector<std::string> train_scenarios{"train-1", "train-2", "train-3"};  // >= 1 entry
  std::vector<std::string> test_scenarios{"test-1", "test-2", "test-3"};      // may be empty
  // Fires the gains were not tuned for (e.g. the FARSITE-grade `ridge`): reproduce flies them
  // after the evolution at the nearest-point rule (the main fleet: balanced and hand-tuned
  // gains kinematic, the balanced as rigid bodies; the reduced fleet: balanced, kinematic) and
  // reports how the tuned gains transfer; evaluate --experiment flies them as set "transfer".
  // May be empty (the default).
  std::vector<std::string> transfer_scenarios;
  int ablation_uav_count = 8;           // fleet size of the reduced-fleet run, [1, 200] (paper: 8)
  // How every fitness run (and evolve's, reproduce's runs of the evolved gains) flies and pays
  // (docs/design.md section 11): the paper's kinematic fleet and Table I constants by default;
  // rigid-body with physical energy makes the energy objective a real trade-off. Physical
  // energy needs rigid-body dynamics; rigid bodies fly each scenario's rigid_body.airframe.
  sim::Dynamics dynamics = sim::Dynamics::kKinematic;
  sim::EnergyModel energy = sim::EnergyModel::kIdealised;
  // The potential field's mode in every run (control.field_mode, docs/model.md "Field
  // modes"): each scenario's own (`scenario`, the default), or `paper` / `smooth` for all.
  enum class FieldMode { kScenario, kPaper, kSmooth };
  FieldMode field_mode = FieldMode::kScenario;
  OptimizerSection optimizer;
};

/// The field mode every run of `e` flies, or nullopt for each scenario's own.
std::optional<control::FieldMode> ExperimentFieldMode(const ExperimentConfig& e);

/// "" if `e`'s dynamics and energy model go together, else why not (physical energy needs
/// rigid-body dynamics).
std::string FlightProblem(const ExperimentConfig& e);

/// The scenario `name_or_path` (config::ReadScenario) as `experiment` runs it: its fleet size,
/// steps and dt_s replaced by the experiment's, and its field mode when the experiment sets one.
sim::Scenario ReadExperimentScenario(const std::string& name_or_path, const ExperimentConfig& experiment);

}  // namespace firetrack::config
