#include "app/evolution.hpp"

#include <iostream>
#include <optional>
#include <utility>

#include "app/progress.hpp"
#include "core/error.hpp"
#include "exec/thread_executor.hpp"
#include "io/atomic_file.hpp"
#include "io/evolution_output.hpp"
#include "io/staged_output.hpp"
#include "sim/batch.hpp"

namespace firetrack::app {

EvolutionSummary EvolveExperiment(const io::ExperimentConfig& e, unsigned threads, bool resume,
                                  const std::filesystem::path& out, const std::string& label) {
  EvolutionSummary summary;
  const optimizer::EvolutionSettings settings = io::EvolutionSettingsOf(e);
  io::FileCheckpoint checkpoint(out / "checkpoint.txt");
  // Read and checked once, before any work: a refused resume builds no fire, runs nothing.
  std::optional<optimizer::CheckedCheckpoint> stored;
  if (resume) stored = optimizer::EvolutionSession::ReadCheckpoint(settings, checkpoint);
  io::CheckWritableDirectory(out.string());  // --out must take files, before the fires are built
  // The training fires, built once and shared by every evaluation on every thread.
  const auto start = Clock::now();
  sim::RunContext train;
  for (const std::string& name : e.train_scenarios) train.AddScenario(io::ReadExperimentScenario(name, e));
  summary.fire_history_s = SecondsSince(start);
  io::EnsureDirectory(out);
  std::filesystem::remove(out / kDoneMarker);  // the set is incomplete until the end
  exec::ThreadExecutor executor(threads);
  NoteThreads(threads, executor);
  optimizer::BatchFitness fitness = sim::MeanObjectivesFitness(train, executor);
  optimizer::EvolutionSession session =
      stored ? optimizer::EvolutionSession::Resume(settings, std::move(fitness), checkpoint, std::move(*stored))
             : optimizer::EvolutionSession::Start(settings, std::move(fitness), checkpoint);
  if (resume) std::cerr << label << ": resuming after generation " << session.generation() << "\n";
  session.Run([&](const optimizer::EvolutionSession& s) {
    io::WriteGenerationsCsv(out / "generations.csv", s.generations());
    PrintGeneration(label, s);
  });
  io::WriteEvolutionOutputs(out, session, e);
  io::WriteFileAtomic(out / kDoneMarker, "firetrack evolve: complete after generation " +
                                             std::to_string(session.generation()) + "\n");
  summary.front = session.Front();
  summary.balanced = session.BalancedIndex();
  summary.evaluations = session.evaluations();
  summary.evolution_s = session.elapsed_s();
  return summary;
}

}  // namespace firetrack::app
