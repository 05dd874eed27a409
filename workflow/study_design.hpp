#pragma once
// A sensitivity study's design and analysis (docs/design.md section 17; docs/sensitivity.md):
// the base point, the sample (Morris trajectories, Saltelli rows, OAT sweeps) in unit and
// physical coordinates, the checkpoint's fingerprint, the blocks between checkpoints, and
// the indices with their noise floors. The runs themselves are workflow/study.hpp's.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "config/study_config.hpp"
#include "output/study_output.hpp"
#include "sensitivity/factor.hpp"
#include "sim/study.hpp"

namespace firetrack::workflow {

/// The design: unit coordinates, physical values, the rows as run (OAT: NaN for the factors
/// at the base point), and the rows of one group (a trajectory, base row or sweep).
struct Design {
  Eigen::MatrixXd unit;
  Eigen::MatrixXd physical;
  std::vector<std::vector<double>> run_rows;
  std::size_t group_rows = 1;
  std::vector<double> oat_base;
};

/// The study's parameters as factors, in the file's order.
std::vector<sensitivity::Factor> Factors(const config::StudyConfig& study);

/// What every point of a simulation study flies: each scenario with the study's fleet size
/// and steps (core::InputError naming the study file when that breaks it), an airframe per
/// scenario, the gains, one variant per dynamics, the parameters and the outputs.
sim::StudyBase MakeBase(const config::StudyConfig& study);

/// The base point's value of each parameter (OAT's other factors): the first scenario's,
/// its airframe's, the gains'; the middle of the bounds for the Ishigami model (`base` null).
std::vector<double> BaseValues(const config::StudyConfig& study, const sim::StudyBase* base);

/// The study's design from its method's sampler (seeded by the study's seed); integer
/// parameters rounded; OAT rows carry NaN for the factors held at the base.
Design MakeDesign(const config::StudyConfig& study, const std::vector<double>& base_values);

/// Everything the rows' outputs depend on, as text (the checkpoint's fingerprint): method,
/// model, scenarios, gains, airframe, fleet, steps, energy, replicates, dynamics, outputs and
/// every value of the design, bit for bit.
std::string Fingerprint(const config::StudyConfig& study, const Design& design, const std::vector<std::string>& outputs);

/// Refuses (core::InputError naming the study file) a design with a row the scenarios or
/// airframes cannot fly, before any run.
void CheckDesign(const config::StudyConfig& study, const sim::StudyBase& base, const Design& design);

/// The indices of output `output` of a finished study, with its replicate noise floor and
/// which effects lie below it; bootstrap draws seeded by the study's seed + 1.
output::StudyOutputIndices Analyze(const config::StudyConfig& study, const Design& design,
                                   const output::StudyOutcome& outcome, std::size_t output);

/// The rows run between two checkpoints: whole groups (trajectories, base rows, sweeps), at
/// least 4 runs per worker of `concurrency`, and at most 200 checkpoints per study.
std::size_t BlockRows(const Design& design, std::size_t jobs_per_point, int concurrency);

/// The report's lines describing the base point (scenarios, gains, flight, airframe,
/// replicates); the Ishigami model's one line when `base` is null.
std::vector<std::string> BaseDescription(const config::StudyConfig& study, const sim::StudyBase* base);

}  // namespace firetrack::workflow
