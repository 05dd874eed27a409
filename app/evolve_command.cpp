#include "app/evolve_command.hpp"

#include <iostream>

#include "app/cli_checks.hpp"
#include "app/evolution.hpp"
#include "app/progress.hpp"
#include "core/error.hpp"
#include "output/output_paths.hpp"
#include "config/config_reader.hpp"

namespace firetrack::app {

std::string CheckPopulation(std::string& value) {
  std::string problem = IntegerIn(8, 100000)(value);
  if (problem.empty() && std::stoll(value) % 4 == 0) return {};
  return "expected a multiple of 4 in [8, 100000] (pagmo's NSGA-II), got '" + value + "'";
}

CLI::App* AddEvolveCommand(CLI::App& app, EvolveOptions& o) {
  CLI::App* cmd = app.add_subcommand("evolve", "Tune the 20 potential-field gains with NSGA-II");
  cmd->add_option("--experiment", o.experiment, "Experiment name (paper) or YAML file")->capture_default_str()->check(NonEmpty());
  cmd->add_option("--generations", o.generations, "Generations (default: the experiment's)")
      ->check(IntegerIn(1, 100000));
  cmd->add_option("--population", o.population, "Population size, a multiple of 4 and >= 8")
      ->check(CLI::Validator(CheckPopulation, "MULTIPLE OF 4, >= 8"));
  cmd->add_option("--seed", o.seed, "NSGA-II seed (default: the experiment's)")->check(IntegerIn(0, 4294967295LL));
  cmd->add_option("--dynamics", o.dynamics, "Fitness runs' dynamics: kinematic or rigid-body (default: the experiment's)")
      ->check(OneOf({"kinematic", "rigid-body"}));
  cmd->add_option("--energy", o.energy,
                  "Fitness runs' energy model: idealised or physical (rigid body only; default: the experiment's)")
      ->check(OneOf({"idealised", "physical"}));
  cmd->add_option("--steps", o.steps, "Steps per fitness run (default: the experiment's)")->check(IntegerIn(1, 1000000));
  cmd->add_option("--threads", o.threads, "Evaluation threads (default: one per core; under mpirun: per worker rank, default 1)")
      ->check(ThreadCount());
  cmd->add_flag("--resume", o.resume, "Continue from the checkpoint in --out");
  cmd->add_option("--out", o.out, "Output directory (created if missing)")->required();
  return cmd;
}

void RunEvolve(const EvolveOptions& o) {
  config::ExperimentConfig e = config::ReadExperiment(o.experiment);
  if (o.generations > 0) e.optimizer.generations = o.generations;
  if (o.population > 0) e.optimizer.population = o.population;
  if (o.seed >= 0) e.optimizer.seed = static_cast<std::uint32_t>(o.seed);
  if (!o.dynamics.empty()) e.dynamics = *sim::ParseDynamics(o.dynamics);
  if (!o.energy.empty()) e.energy = *sim::ParseEnergyModel(o.energy);
  if (o.steps > 0) e.steps = o.steps;
  if (const std::string problem = config::FlightProblem(e); !problem.empty()) {
    throw core::InputError(o.experiment, 0, "--energy", problem + " (--dynamics, or the experiment's `dynamics`)");
  }
  output::PathPlan paths;
  paths.Input(o.experiment, "--experiment");
  for (const std::string& g : e.optimizer.initial_gains) paths.Input(g, "optimizer.initial_gains");
  paths.OutputDirectory(o.out, "--out", output::written::kEvolve);
  paths.Check();
  const std::filesystem::path out(o.out);  // checked by EvolveExperiment before any work
  const EvolutionSummary r = EvolveExperiment(e, o.threads, o.resume, out, "evolve");
  const optimizer::Individual& b = r.front.at(static_cast<std::size_t>(r.balanced));
  std::cerr << "evolve: " << r.evaluations << " evaluations; front of " << r.front.size() << "; balanced FC "
            << b.coverage << ", RE " << b.energy_remaining << "; fire " << r.fire_history_s << " s, evolution "
            << r.evolution_s << " s; wrote " << out.string() << "\n";
}

}  // namespace firetrack::app
