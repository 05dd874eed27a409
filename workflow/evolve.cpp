#include "workflow/commands.hpp"

#include <cstdint>
#include <filesystem>

#include "config/config_reader.hpp"
#include "core/error.hpp"
#include "output/output_paths.hpp"
#include "workflow/evolution.hpp"

namespace firetrack::workflow {

Written Evolve(const EvolveRequest& o, const ProgressSink& say) {
  config::ExperimentConfig e = config::ReadExperiment(o.experiment);
  if (o.generations > 0) e.optimizer.generations = o.generations;
  if (o.population > 0) e.optimizer.nsga2.population = o.population;
  if (o.seed >= 0) e.optimizer.nsga2.seed = static_cast<std::uint32_t>(o.seed);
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
  const EvolutionSummary r = EvolveExperiment(e, o.threads, o.resume, out, "evolve", say);
  const optimizer::Individual& b = r.front.at(static_cast<std::size_t>(r.balanced));
  Line(say) << "evolve: " << r.evaluations << " evaluations; front of " << r.front.size() << "; balanced FC "
            << b.coverage << ", RE " << b.energy_remaining << "; fire " << r.fire_history_s << " s, evolution "
            << r.evolution_s << " s; wrote " << out.string();
  return FilesIn(out, output::written::kEvolve);
}

}  // namespace firetrack::workflow
