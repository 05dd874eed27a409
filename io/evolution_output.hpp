#pragma once
// The files `firetrack evolve` writes (DESIGN section 14): generations.csv, front.csv,
// population.csv, balanced.yaml; and gains files in general.

#include <filesystem>
#include <string>
#include <vector>

#include "core/gains.hpp"

namespace firetrack::io {

/// One individual: its chromosome (c1..c10, e1..e10) and averaged objectives.
struct Individual {
  core::Gains gains;
  double coverage = 0.0;          // mean FC over the training scenarios
  double energy_remaining = 0.0;  // mean RE over the training scenarios
};

/// One row of generations.csv.
struct GenerationRow {
  int generation = 0;
  unsigned long long evaluations = 0;  // fitness evaluations so far, initial population included
  double hypervolume = 0.0;            // of the front in (FC, RE) against (0, 0)
  double best_coverage = 0.0;          // highest FC in the population
  double best_energy = 0.0;            // highest RE in the population
  double wall_s = 0.0;                 // wall time since the run began, resumes included
};

/// A gains file that ReadGains reads back bit-identically (numbers in shortest round-trip form).
std::string GainsYaml(const core::Gains& gains, const std::string& name, const std::string& description);

/// Writes individuals as CSV: coverage, energy_remaining, c1..c10, e1..e10 (front.csv, population.csv).
void WriteIndividualsCsv(const std::filesystem::path& path, const std::vector<Individual>& individuals);

void WriteGenerationsCsv(const std::filesystem::path& path, const std::vector<GenerationRow>& rows);

}  // namespace firetrack::io
