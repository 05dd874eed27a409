#include "workflow/commands.hpp"

#include <filesystem>

#include "config/config_reader.hpp"
#include "config/study_schema.hpp"
#include "core/error.hpp"
#include "output/output_paths.hpp"
#include "workflow/study.hpp"

namespace firetrack::workflow {

namespace {

// An override for a method the study does not use is refused: it would change nothing.
void RequireMethod(const config::StudyConfig& s, config::StudyMethod method, const char* option) {
  if (s.method != method) {
    throw core::InputError("", 0, option,
                           std::string("applies to method ") + config::StudyMethodName(method) + "; study " + s.name +
                               " (" + s.source + ") uses method " + config::StudyMethodName(s.method));
  }
}

}  // namespace

config::StudyConfig ReadStudyRequest(const SensitivityRequest& o) {
  config::StudyConfig s = config::ReadStudy(o.study);
  if (o.trajectories > 0) {
    RequireMethod(s, config::StudyMethod::kMorris, "--trajectories");
    s.morris.trajectories = o.trajectories;
  }
  if (o.base_samples > 0) {
    RequireMethod(s, config::StudyMethod::kSobol, "--base-samples");
    s.sobol.base_samples = o.base_samples;
  }
  if (o.points > 0) {
    RequireMethod(s, config::StudyMethod::kOat, "--points");
    s.oat.points = o.points;
  }
  if (s.model == config::StudyModel::kIshigami && (o.steps > 0 || o.replicates > 0)) {
    throw core::InputError("", 0, o.steps > 0 ? "--steps" : "--replicates",
                           "model ishigami runs no simulation, so it has no steps or replicates");
  }
  if (o.steps > 0) s.steps = o.steps;
  if (o.replicates > 0) s.replicates = o.replicates;
  // Sizes that drive allocation, checked before anything is built (the file's keys as
  // --trajectories, --base-samples, --points and --replicates left them).
  if (const config::StudySize size = config::StudySizeOf(s); !size.problem.empty()) {
    throw core::InputError(s.source, 0, size.key, size.problem);
  }
  return s;
}

Written Sensitivity(const SensitivityRequest& o, const ProgressSink& say, const std::atomic<bool>* stop) {
  output::PathPlan paths;
  paths.Input(o.study, "--study");
  paths.OutputDirectory(o.out, "--out", output::written::kSensitivity);
  const config::StudyConfig s = ReadStudyRequest(o);
  paths.Check();
  const std::filesystem::path out(o.out);
  const StudySummary r = RunStudy(s, o.threads, o.resume, out, "sensitivity", say, stop);
  Line(say) << "sensitivity: " << s.name << ", " << config::StudyMethodName(s.method) << ", " << r.rows << " points ("
            << r.rows_resumed << " from the checkpoint), " << r.runs << " runs in " << r.wall_s << " s; "
            << (r.wrote_files ? "wrote " : "left as it was: ") << out.string();
  return FilesIn(out, output::written::kSensitivity);
}

}  // namespace firetrack::workflow
