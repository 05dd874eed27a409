#include "workflow/study_files.hpp"

#include "output/atomic_file.hpp"
#include "plot/study_figures.hpp"
#include "report/study_report.hpp"

namespace firetrack::workflow {

void WriteStudyOutputs(const std::filesystem::path& out, const output::StudyOutcome& outcome) {
  output::WriteStudyData(out, outcome);
  output::EnsureDirectory(out);
  plot::RenderStudyFigures(out, outcome);
  report::WriteStudyReport(out, outcome);
}

}  // namespace firetrack::workflow
