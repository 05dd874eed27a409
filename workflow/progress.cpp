#include "workflow/progress.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "core/error.hpp"

namespace firetrack::workflow {

double SecondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

exec::ProgressFunction BatchProgress(const ProgressSink& say, const std::string& label, std::function<std::string(std::size_t)> describe,
                                     std::size_t every) {
  const auto start = Clock::now();
  return [=](std::size_t done, std::size_t total, std::size_t index) {
    if (done % std::max<std::size_t>(1, every) != 0 && done != total) return;
    const double elapsed = SecondsSince(start);
    const double eta = elapsed / static_cast<double>(done) * static_cast<double>(total - done);
    Line(say) << label << ": run " << done << "/" << total << " (" << describe(index) << ") done, "
              << static_cast<int>(elapsed) << " s elapsed, ETA " << static_cast<int>(eta) << " s";
  };
}

void SayGeneration(const ProgressSink& say, const std::string& label, const optimizer::EvolutionSession& session) {
  const std::vector<optimizer::GenerationRow>& rows = session.generations();
  const optimizer::GenerationRow& r = rows.back();
  const int done = r.generation, target = session.target_generations();
  const double per_gen = done > 0 ? (r.wall_s - rows.front().wall_s) / std::max(1, done) : 0.0;
  char line[256];
  std::snprintf(line, sizeof line,
                "%s: generation %d/%d, %llu evaluations, best FC %.4f, best RE %.4f, hypervolume %.5f, %.1f s, "
                "ETA %.0f s",
                label.c_str(), done, target, r.evaluations, r.best_coverage, r.best_energy, r.hypervolume, r.wall_s,
                per_gen * std::max(0, target - done));
  say(line);
}

void NoteThreads(const ProgressSink& say, unsigned requested, const exec::Executor& executor) {
  if (requested == 0 || static_cast<long long>(requested) <= executor.concurrency()) return;
  Line(say) << "note: --threads " << requested << ": this machine runs " << executor.concurrency()
            << " at once; using " << executor.concurrency();
}

}  // namespace firetrack::workflow
