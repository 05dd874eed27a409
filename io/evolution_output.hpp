#pragma once
// The files `firetrack evolve` writes (DESIGN section 14): generations.csv, front.csv,
// population.csv, balanced.yaml, front.png/.svg and checkpoint.txt; gains files in general;
// and the evolution settings an experiment file asks for.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/gains.hpp"
#include "io/experiment_config.hpp"
#include "optimizer/evolution_session.hpp"
#include "sensitivity/study_session.hpp"

namespace firetrack::io {

/// A gains file that ReadGains reads back bit-identically (numbers in shortest round-trip form).
std::string GainsYaml(const core::Gains& gains, const std::string& name, const std::string& description);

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

/// The session settings of `experiment`: its optimizer section, its initial gains (read
/// through ReadGains) and the problem part of the fingerprint (name, training scenarios,
/// fleet, steps, dt).
optimizer::EvolutionSettings EvolutionSettingsOf(const ExperimentConfig& experiment);

/// Writes generations.csv, front.csv, population.csv, balanced.yaml and front.png/.svg of
/// `session` into `dir` (which must exist), each atomically.
void WriteEvolutionOutputs(const std::filesystem::path& dir, const optimizer::EvolutionSession& session,
                           const ExperimentConfig& experiment);

}  // namespace firetrack::io
