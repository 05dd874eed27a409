#pragma once
// The files of a finished sensitivity study (docs/design.md section 17): problem.json, samples.csv,
// results.csv, indices.csv (output/study_output.hpp), the figures (plot/study_figures.hpp)
// and report.md (report/study_report.hpp).

#include <filesystem>

#include "output/study_output.hpp"

namespace firetrack::workflow {

/// Writes every file of `outcome` into `out` (created when missing), each atomically; the
/// figures before report.md, so that the report never links a figure that is not there.
void WriteStudyOutputs(const std::filesystem::path& out, const output::StudyOutcome& outcome);

}  // namespace firetrack::workflow
