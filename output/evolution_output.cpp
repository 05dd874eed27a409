#include "output/evolution_output.hpp"

#include <cstdio>
#include <system_error>

#include "core/error.hpp"
#include "core/param_table.hpp"
#include "output/atomic_file.hpp"
#include "config/gains_writer.hpp"
#include "output/csv_writer.hpp"
#include "config/input_file.hpp"

namespace firetrack::output {


void WriteIndividualsCsv(const std::filesystem::path& path, const std::vector<optimizer::Individual>& individuals) {
  std::vector<std::string> header = {"coverage", "energy_remaining"};
  for (const char* prefix : {"c", "e"}) {
    for (int i = 1; i <= core::kGainPairs; ++i) header.push_back(std::string(prefix).append(std::to_string(i)));
  }
  CsvWriter csv(std::move(header));
  for (const optimizer::Individual& ind : individuals) {
    csv.Add(ind.coverage).Add(ind.energy_remaining);
    for (double c : ind.gains.c) csv.Add(c);
    for (double e : ind.gains.e) csv.Add(e);
    csv.EndRow();
  }
  csv.Save(path);
}

void WriteGenerationsCsv(const std::filesystem::path& path, const std::vector<optimizer::GenerationRow>& rows) {
  CsvWriter csv({"generation", "evaluations", "hypervolume", "best_coverage", "best_energy", "wall_s"});
  for (const optimizer::GenerationRow& r : rows) {
    csv.Add(r.generation).Add(r.evaluations).Add(r.hypervolume).Add(r.best_coverage).Add(r.best_energy)
        .Add(r.wall_s).EndRow();
  }
  csv.Save(path);
}

std::optional<std::string> FileCheckpoint::Load() const {
  std::error_code error;
  if (std::filesystem::status(path_, error).type() == std::filesystem::file_type::not_found) return std::nullopt;
  return config::ReadInputFile(path_.string(), "--resume", kMaxCheckpointBytes);  // a regular file, capped
}

void FileCheckpoint::Save(const std::string& text) { WriteFileAtomic(path_, text); }

void WriteEvolutionData(const std::filesystem::path& dir, const optimizer::EvolutionSession& session,
                           const config::ExperimentConfig& e) {
  const std::vector<optimizer::Individual> population = session.Population();
  const std::vector<optimizer::Individual> front = session.Front();
  const int balanced = session.BalancedIndex();
  WriteGenerationsCsv(dir / "generations.csv", session.generations());
  WriteIndividualsCsv(dir / "front.csv", front);
  WriteIndividualsCsv(dir / "population.csv", population);
  const optimizer::Individual& b = front.at(static_cast<std::size_t>(balanced));
  char description[200];
  std::snprintf(description, sizeof description,
                "balanced solution of NSGA-II on %s, seed %u, generation %d: mean FC %.6f, RE %.6f", e.name.c_str(),
                e.optimizer.nsga2.seed, session.generation(), b.coverage, b.energy_remaining);
  WriteFileAtomic(dir / "balanced.yaml", config::GainsYaml(b.gains, e.name + "-balanced", description));
}

}  // namespace firetrack::output
