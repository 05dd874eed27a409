#pragma once
// report.md and the figures of a finished study (placeholder declaration; see the report branch).

#include <filesystem>

#include "io/study_output.hpp"

namespace firetrack::io {
void WriteStudyReport(const std::filesystem::path& out_dir, const StudyOutcome& outcome);
}  // namespace firetrack::io
