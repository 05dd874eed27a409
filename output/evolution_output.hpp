#pragma once
// The data files `firetrack evolve` writes (docs/design.md section 14): generations.csv, front.csv,
// population.csv, balanced.yaml and checkpoint.txt (a FileCheckpoint, which a sensitivity
// study uses too).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/gains.hpp"
#include "config/experiment_config.hpp"
#include "optimizer/evolution_session.hpp"
#include "sensitivity/study_session.hpp"

namespace firetrack::output {

/// Writes individuals as CSV: coverage, energy_remaining, c1..c10, e1..e10 (front.csv, population.csv).
void WriteIndividualsCsv(const std::filesystem::path& path, const std::vector<optimizer::Individual>& individuals);

void WriteGenerationsCsv(const std::filesystem::path& path, const std::vector<optimizer::GenerationRow>& rows);

/// A checkpoint kept in one file, written atomically (WriteFileAtomic): evolve's and a
/// sensitivity study's (both interfaces ask for the same three functions).
class FileCheckpoint final : public optimizer::CheckpointStore, public sensitivity::StudyStore {
 public:
  /// The largest checkpoint Load reads: population 100000 (the experiment schema's most)
  /// takes about 60 MiB.
  static constexpr std::size_t kMaxCheckpointBytes = std::size_t{256} << 20;

  explicit FileCheckpoint(std::filesystem::path path) : path_(std::move(path)) {}
  /// The file's text, or nullopt when it does not exist. Throws core::InputError (the path,
  /// key "--resume") for a file that is not a regular file, is larger than
  /// kMaxCheckpointBytes or cannot be read.
  std::optional<std::string> Load() const override;
  void Save(const std::string& text) override;
  std::string label() const override { return path_.string(); }

 private:
  std::filesystem::path path_;
};

/// Writes generations.csv, front.csv, population.csv and balanced.yaml of `session` into
/// `dir` (which must exist), each atomically (the front figure: workflow/evolution_files.hpp).
void WriteEvolutionData(const std::filesystem::path& dir, const optimizer::EvolutionSession& session,
                        const config::ExperimentConfig& experiment);

}  // namespace firetrack::output
