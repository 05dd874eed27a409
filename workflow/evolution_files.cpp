#include "workflow/evolution_files.hpp"

#include <string>
#include <vector>

#include "output/evolution_output.hpp"
#include "plot/front_figure.hpp"

namespace firetrack::workflow {

void WriteEvolutionOutputs(const std::filesystem::path& dir, const optimizer::EvolutionSession& session,
                           const config::ExperimentConfig& e) {
  output::WriteEvolutionData(dir, session, e);
  const std::vector<optimizer::Individual> population = session.Population();
  const std::vector<optimizer::Individual> front = session.Front();
  const int balanced = session.BalancedIndex();
  plot::FrontFigure fig;
  for (const optimizer::Individual& i : population) fig.population.push_back({i.coverage, i.energy_remaining});
  for (const optimizer::Individual& i : front) fig.front.push_back({i.coverage, i.energy_remaining});
  fig.balanced = balanced;
  fig.title = "NSGA-II front, " + e.name + " experiment, generation " + std::to_string(session.generation());
  fig.subtitle = "population " + std::to_string(e.optimizer.nsga2.population) + ", seed " +
                 std::to_string(e.optimizer.nsga2.seed) + ", mean over " + std::to_string(e.train_scenarios.size()) +
                 " training scenarios, " + std::to_string(e.uav_count) + " UAVs, " + std::to_string(e.steps) + " steps, " +
                 sim::DynamicsName(e.dynamics) + ", " + sim::EnergyModelName(e.energy) + " energy";
  plot::RenderFrontFigure(fig, dir / "front.png", dir / "front.svg");
}

}  // namespace firetrack::workflow
