#include "workflow/commands.hpp"

#include <filesystem>
#include <iomanip>
#include <numbers>
#include <optional>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "output/calibration_output.hpp"
#include "config/config_reader.hpp"
#include "output/output_paths.hpp"
#include "output/staged_output.hpp"
#include "optimizer/calibration.hpp"
#include "sim/calibration_flights.hpp"
#include "sim/pack_mass.hpp"
#include "sim/parameter_paths.hpp"
#include "workflow/parallel.hpp"

namespace firetrack::workflow {
namespace {

constexpr const char* kReportName = "calibration.json";

std::string Residuals(const std::vector<std::string>& regimes, const std::vector<double>& r) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(2) << std::showpos;
  for (std::size_t i = 0; i < r.size(); ++i) out << (i ? " " : "") << regimes[i] << " " << r[i];
  return out.str();
}

/// The airframe's regimes and their targets, without unknowns (what a check compares with).
optimizer::CalibrationProblem Regimes(const sim::Airframe& airframe) {
  optimizer::CalibrationProblem problem;
  for (int i = 0; i < sim::kCalibrationRegimes; ++i) {
    const auto regime = static_cast<sim::CalibrationRegime>(i);
    problem.regimes.emplace_back(sim::RegimeName(regime));
    problem.targets_w.push_back(sim::RegimeTarget_w(airframe, regime));
  }
  return problem;
}

/// The fit's problem: the airframe's regimes and targets, its free keys from their values
/// (exit 2 for one that starts at 0: the fit scales by it), the analytic model and the flights.
optimizer::CalibrationProblem Problem(const sim::Airframe& airframe, const std::string& label,
                                      const sim::CalibrationFlights& flights) {
  optimizer::CalibrationProblem problem = Regimes(airframe);
  for (const std::string& path : flights.free()) {
    const double start = sim::AirframeValue(airframe, path);
    if (start == 0.0) {
      throw core::InputError(label, 0, path,
                             "is 0; the fit scales each key calibration.free names by its start value, so it must "
                             "start non-zero");
    }
    problem.unknowns.push_back({path, start});
  }
  problem.feasible = [&flights](const std::vector<double>& x) { return flights.Feasible(x); };
  problem.model = [&flights](const std::vector<double>& x) { return sim::ModelCalibrationPowers_w(flights.With(x)); };
  problem.measure = [&flights](const std::vector<std::vector<double>>& xs) { return flights.MeanPowers(xs); };
  return problem;
}

/// Each Levenberg-Marquardt iteration's residuals and values, on stderr.
optimizer::CalibrationOptions Options(const optimizer::CalibrationProblem& problem, const ProgressSink& say) {
  optimizer::CalibrationOptions options;
  options.progress = [&problem, say](const optimizer::CalibrationProgress& p) {
    Line line(say);
    line << "  " << p.stage << " iteration " << p.iteration << " (" << p.evaluations
              << (p.stage == "model" ? " evaluations" : " x 3 flights") << "): residuals "
              << Residuals(problem.regimes, p.residuals) << "; " << std::setprecision(9);
    for (std::size_t j = 0; j < p.x.size(); ++j) line << (j ? ", " : "") << problem.unknowns[j].name << " " << p.x[j];
  };
  return options;
}

// An output file option: a file path (not a directory, not empty).
std::filesystem::path OutputFile(const std::string& value, const std::string& key) {
  const std::filesystem::path path = std::filesystem::path(value).lexically_normal();
  if (value.empty() || !path.has_filename() || std::filesystem::is_directory(path)) {
    throw core::InputError(value, 0, key, "is a directory or empty; give a file");
  }
  return path;
}

// The directory a file goes in ("." for a bare name).
std::filesystem::path DirectoryOf(const std::filesystem::path& file) {
  return file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
}

// Each regime's flown and analytic power against its target, one line each, on stderr.
void SayRegimes(const ProgressSink& say, const sim::Airframe& airframe, const std::vector<sim::SteadyFlightResult>& flights,
                  const std::vector<double>& model_w) {
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;
  for (int i = 0; i < sim::kCalibrationRegimes; ++i) {
    const auto regime = static_cast<sim::CalibrationRegime>(i);
    const sim::SteadyFlightResult& f = flights[static_cast<std::size_t>(i)];
    const double target = sim::RegimeTarget_w(airframe, regime);
    Line(say) << "  " << sim::RegimeName(regime) << ": " << std::setprecision(7) << f.mean_power_w << " W in Bullet, "
              << model_w[static_cast<std::size_t>(i)] << " W analytic; target " << target << " W (residual "
              << std::showpos << std::setprecision(3) << (f.mean_power_w - target) / target << std::noshowpos
              << "); rotor speed " << std::setprecision(5) << f.mean_rotor_speed_rad_s << " rad/s, tilt "
              << std::setprecision(3) << f.mean_tilt_rad * kDegPerRad << " deg";
  }
}

// --check: the airframe's three regimes flown as it is, nothing fitted; calibration.json
// only with --report.
Written RunCheck(const CalibrateRequest& o, const ProgressSink& say) {
  const auto start = Clock::now();
  const config::AirframeSource source = config::ReadAirframeSource(o.airframe);
  const sim::Airframe airframe = config::ParseAirframe(source.text, source.label);
  std::optional<output::StagedOutput> report_stage;
  std::filesystem::path report;
  if (!o.report.empty()) {
    report = OutputFile(o.report, "--report");
    output::PathPlan paths;
    paths.Input(o.airframe, "--airframe");
    paths.OutputFile(report, "--report");
    paths.Check();
    report_stage.emplace(DirectoryOf(report).string(), "--report");
  }
  const optimizer::CalibrationProblem regimes = Regimes(airframe);
  output::CalibrationOutcome outcome;
  outcome.source = &source;
  outcome.problem = &regimes;
  outcome.settings.physics_hz = o.physics_hz;
  outcome.pack = sim::ImpliedPackMass(airframe);
  Line(say) << "firetrack calibrate --check: " << airframe.name << " (" << source.label << "), nothing fitted; "
            << o.physics_hz << " Hz, settle " << outcome.settings.settle_s << " s, average "
            << outcome.settings.window_s << " s\n  " << sim::PackMassLine(outcome.pack);
  const std::unique_ptr<exec::Executor> executor_owner = MakeExecutor(o.threads, say);
  exec::Executor& executor = *executor_owner;
  const sim::CalibrationFlights flights(airframe, {}, outcome.settings, executor);
  outcome.flights = flights.Fly({{}}).front();
  outcome.model_w = sim::ModelCalibrationPowers_w(airframe);
  SayRegimes(say, airframe, outcome.flights, outcome.model_w);
  outcome.wall_time_s = SecondsSince(start);
  output::WriteCalibrationCheck(outcome, report_stage ? report_stage->dir() / report.filename() : std::filesystem::path());
  Written written;
  if (report_stage) {
    written.files = report_stage->Commit();
    Line(say) << "  wrote " << report.string();
  }
  return written;
}

}  // namespace

Written Calibrate(const CalibrateRequest& o, const ProgressSink& say) {
  if (o.check) return RunCheck(o, say);
  const auto start = Clock::now();
  if (o.out.empty()) throw core::InputError("", 0, "--out", "is required (or give --check to fit nothing)");
  // Read and check every input before anything is flown or written.
  const config::AirframeSource source = config::ReadAirframeSource(o.airframe);
  const sim::Airframe airframe = config::ParseAirframe(source.text, source.label);
  if (airframe.calibration.free.empty()) {
    throw core::InputError(source.label, 0, "calibration.free",
                           "lists no parameter to fit (`firetrack calibrate --check` flies the airframe as it is)");
  }
  for (const std::string& path : airframe.calibration.free) {
    if (const std::string problem = sim::AirframePathProblem(airframe, path); !problem.empty()) {
      throw core::InputError(source.label, 0, "calibration.free", problem);
    }
  }
  const std::filesystem::path out = OutputFile(o.out, "--out");
  const std::filesystem::path report = OutputFile(o.report.empty() ? (out.parent_path() / kReportName).string() : o.report, "--report");
  output::PathPlan paths;
  paths.Input(o.airframe, "--airframe");
  paths.OutputFile(out, "--out");
  paths.OutputFile(report, "--report");
  paths.Check();
  // Both files are staged and moved into place together at the end (output/staged_output.hpp).
  output::StagedOutput out_stage(DirectoryOf(out).string(), "--out");
  std::optional<output::StagedOutput> report_stage;
  if (DirectoryOf(report) != DirectoryOf(out)) report_stage.emplace(DirectoryOf(report).string(), "--report");
  const std::filesystem::path& report_dir = report_stage ? report_stage->dir() : out_stage.dir();
  output::CalibrationOutcome outcome;
  outcome.source = &source;
  outcome.free = airframe.calibration.free;
  outcome.settings.physics_hz = o.physics_hz;
  const std::unique_ptr<exec::Executor> executor_owner = MakeExecutor(o.threads, say);
  exec::Executor& executor = *executor_owner;
  const sim::CalibrationFlights flights(airframe, outcome.free, outcome.settings, executor);
  const optimizer::CalibrationProblem problem = Problem(airframe, source.label, flights);
  outcome.problem = &problem;
  outcome.options = Options(problem, say);

  Line(say) << "firetrack calibrate: " << airframe.name << " (" << source.label << "), fitting "
            << core::FormatList(outcome.free) << " to hover " << problem.targets_w[0] << " W, climb "
            << problem.targets_w[1] << " W, level " << problem.targets_w[2] << " W; " << o.physics_hz
            << " Hz, settle " << outcome.settings.settle_s << " s, average " << outcome.settings.window_s << " s\n  "
            << sim::PackMassLine(sim::ImpliedPackMass(airframe));
  const optimizer::CalibrationFit fit = optimizer::FitCalibration(problem, outcome.options);
  outcome.fit = &fit;
  // The calibrated airframe flown once more for the report's diagnostics (deterministic: the
  // same powers as the fit's last point).
  const sim::Airframe calibrated = flights.With(fit.fitted);
  outcome.flights = flights.Fly({fit.fitted}).front();
  outcome.model_w = sim::ModelCalibrationPowers_w(calibrated);
  outcome.pack = sim::ImpliedPackMass(calibrated);
  outcome.wall_time_s = SecondsSince(start);
  const output::CalibrationRecord record =
      output::WriteCalibration(outcome, out, report, out_stage.dir() / out.filename(), report_dir / report.filename());
  Written written{out_stage.Commit()};
  if (report_stage) {
    for (const std::filesystem::path& f : report_stage->Commit()) written.files.push_back(f);
  }
  Line(say) << "  fitted in " << fit.iterations << " iterations, " << record.flights << " flights, "
            << record.wall_time_s << " s; residuals " << Residuals(problem.regimes, fit.residuals)
            << "\n  calibrated: " << sim::PackMassLine(outcome.pack) << "\n  wrote " << out.string() << ", "
            << report.string();
  return written;
}

}  // namespace firetrack::workflow
