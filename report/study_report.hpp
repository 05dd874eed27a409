#pragma once
// report.md of a finished sensitivity study (docs/design.md section 17) and its figures
// (plot/study_figures.hpp). The report says what was run (method settings, base point,
// replicates, runs, wall time), then per output a table of the parameters ranked by
// importance (Morris mu_star, Sobol ST, OAT range) with the effects below the replicate
// noise floor marked, a paragraph reading the numbers in plain words, and the figure. It
// only formats: every number comes from the StudyOutcome.

#include <filesystem>
#include <string>

#include "output/study_output.hpp"

namespace firetrack::report {

/// The whole report.md; figure links point at the files WriteStudyReport renders beside it.
std::string StudyReportMarkdown(const output::StudyOutcome& outcome);

/// Writes `out_dir`/report.md (atomically); the figures it links are plot/study_figures.hpp's
/// RenderStudyFigures, which the caller renders first. Throws core::RunError when the file
/// cannot be written.
void WriteStudyReport(const std::filesystem::path& out_dir, const output::StudyOutcome& outcome);

}  // namespace firetrack::report
