#include "workflow/evolution.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "output/atomic_file.hpp"
#include "config/config_reader.hpp"
#include "output/evolution_output.hpp"
#include "output/signal_cleanup.hpp"
#include "output/staged_output.hpp"
#include "sim/batch.hpp"
#include "config/evolution_settings.hpp"
#include "workflow/evolution_files.hpp"
#include "workflow/flight.hpp"
#include "workflow/parallel.hpp"
#include "workflow/progress.hpp"

namespace firetrack::workflow {
EvolutionSummary EvolveExperiment(const config::ExperimentConfig& e, unsigned threads, bool resume,
                                  const std::filesystem::path& out, const std::string& label,
                                  const ProgressSink& say) {
  EvolutionSummary summary;
  const optimizer::EvolutionSettings settings = config::EvolutionSettingsOf(e);
  output::FileCheckpoint checkpoint(out / "checkpoint.txt");
  // Read and checked once, before any work: a refused resume builds no fire, runs nothing.
  std::optional<optimizer::CheckedCheckpoint> stored;
  if (resume) stored = optimizer::EvolutionSession::ReadCheckpoint(settings, checkpoint);
  if (stored && stored->driver->generation() > settings.generations) {
    throw core::InputError(checkpoint.label(), 0, "--generations",
                           "the checkpoint is at generation " + std::to_string(stored->driver->generation()) +
                               ", past the " + std::to_string(settings.generations) +
                               " asked for (--generations, or the experiment's optimizer.generations); give at least " +
                               std::to_string(stored->driver->generation()));
  }
  output::CheckWritableDirectory(out.string());  // --out must take files, before the fires are built
  // The training fires, built once and shared by every evaluation on every thread.
  const auto start = Clock::now();
  sim::RunContext train;
  sim::Job flight;  // how every fitness run flies (docs/design.md section 11)
  flight.dynamics = e.dynamics;
  flight.energy = e.energy;
  // Rigid-body runs fly each scenario's rigid_body.airframe, read once per name.
  FlightResolver flights({.dynamics = sim::DynamicsName(e.dynamics), .airframe = "", .physics_hz = 0.0,
                          .energy = sim::EnergyModelName(e.energy), .field_mode = ""});
  for (const std::string& name : e.train_scenarios) {
    sim::Scenario scenario = config::ReadExperimentScenario(name, e);
    sim::Job job;
    flights.Resolve(scenario, job, train);
    train.AddScenario(std::move(scenario), job.airframe);
  }
  summary.fire_history_s = SecondsSince(start);
  Line(say) << label << ": fitness runs: " << sim::DynamicsName(e.dynamics) << " with " << sim::EnergyModelName(e.energy)
            << " energy, " << e.steps << " steps, " << e.uav_count << " UAVs, " << e.train_scenarios.size()
            << " training fires";
  output::EnsureDirectory(out);
  output::RemoveLeftovers(out);  // temporaries of a run killed before it could clean up
  output::RemoveFile(out / kDoneMarker);  // the set is incomplete until the end
  const std::unique_ptr<exec::Executor> executor_owner = MakeExecutor(threads, say);
  exec::Executor& executor = *executor_owner;
  optimizer::BatchFitness fitness = sim::MeanObjectivesFitness(train, executor, flight);
  optimizer::EvolutionSession session =
      stored ? optimizer::EvolutionSession::Resume(settings, std::move(fitness), checkpoint, std::move(*stored))
             : optimizer::EvolutionSession::Start(settings, std::move(fitness), checkpoint);
  if (resume) Line(say) << label << ": resuming after generation " << session.generation();
  session.Run([&](const optimizer::EvolutionSession& s) {
    output::WriteGenerationsCsv(out / "generations.csv", s.generations());
    SayGeneration(say, label, s);
  });
  WriteEvolutionOutputs(out, session, e);
  output::WriteFileAtomic(out / kDoneMarker, "firetrack evolve: complete after generation " +
                                             std::to_string(session.generation()) + "\n");
  summary.front = session.Front();
  summary.balanced = session.BalancedIndex();
  summary.evaluations = session.evaluations();
  summary.evolution_s = session.elapsed_s();
  return summary;
}

}  // namespace firetrack::workflow
