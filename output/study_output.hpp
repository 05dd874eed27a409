#pragma once
// A finished study's files (docs/design.md section 17): problem.json (SALib's problem dictionary
// plus scales and the design's settings), samples.csv (the design in physical units),
// results.csv (row, each output's mean, then each output's replicate standard deviation),
// indices.csv (long form: output, parameter, the method's indices, below_noise),
// report.md and the figures (report/study_report.hpp, plot/study_figures.hpp). Every file is written atomically.

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "config/study_config.hpp"
#include "sensitivity/morris.hpp"
#include "sensitivity/oat.hpp"
#include "sensitivity/sobol.hpp"

namespace firetrack::output {

/// The indices of one output.
struct StudyOutputIndices {
  std::string output;
  sensitivity::MorrisIndices morris;  // method morris
  sensitivity::SobolIndices sobol;    // method sobol
  sensitivity::OatIndices oat;        // method oat
  double noise_floor = 0.0;           // in the units of mu_star (Morris), ST (Sobol) or range (OAT); NaN: unknown
  double rms_standard_error = std::numeric_limits<double>::quiet_NaN();  // SE_rms the floor came from
  double output_variance = std::numeric_limits<double>::quiet_NaN();     // Sobol: the V it came from
  std::vector<bool> below_noise;      // per parameter: its effect is below noise_floor
};

/// Everything a study produced.
struct StudyOutcome {
  const config::StudyConfig* config = nullptr;
  std::vector<sensitivity::Factor> factors;  // the parameters, in the file's order
  Eigen::MatrixXd samples;                   // the design, rows x factors, physical units
  std::vector<std::string> outputs;          // output names
  std::vector<std::vector<double>> mean;     // [row][output]
  std::vector<std::vector<double>> std;      // [row][output]: replicate standard deviation, NaN with one replicate
  std::vector<int> failed_runs;              // [row]
  std::vector<StudyOutputIndices> indices;   // per output
  std::vector<double> oat_base;              // OAT: the base point's value per factor (physical)
  std::vector<std::string> base_description; // report lines describing the base point
  int jobs_per_point = 1;
  double wall_s = 0.0;                       // this invocation's runs
  unsigned threads = 1;
};

/// The SALib problem dictionary: {"num_vars", "names", "bounds", "dists", "scales", "method", ...,
/// "salib"}: "dists" in SALib's names ("unif", "logunif"), "salib" the call recipe (which
/// functions, their keyword arguments, where X and Y are).
std::string ProblemJson(const StudyOutcome& outcome);

void WriteProblemJson(const std::filesystem::path& path, const StudyOutcome& outcome);
void WriteSamplesCsv(const std::filesystem::path& path, const StudyOutcome& outcome);
void WriteResultsCsv(const std::filesystem::path& path, const StudyOutcome& outcome);
void WriteIndicesCsv(const std::filesystem::path& path, const StudyOutcome& outcome);

/// problem.json, samples.csv, results.csv and indices.csv into `out` (the whole set, with
/// report.md and the figures: workflow/study_files.hpp).
void WriteStudyData(const std::filesystem::path& out, const StudyOutcome& outcome);

}  // namespace firetrack::output
