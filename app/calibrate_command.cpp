#include "app/calibrate_command.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "io/airframe_writer.hpp"
#include "io/atomic_file.hpp"
#include "io/calibration_output.hpp"
#include "io/config_reader.hpp"
#include "optimizer/calibration.hpp"
#include "sim/parameter_paths.hpp"
#include "sim/steady_flight.hpp"

namespace firetrack::app {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr const char* kReportName = "calibration.json";

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// `base` with the free keys (paths) set to x (problem order); each x_j must be in its range.
sim::Airframe WithValues(const sim::Airframe& base, const std::vector<std::string>& paths,
                         const std::vector<double>& x) {
  sim::Airframe a = base;
  for (std::size_t j = 0; j < paths.size(); ++j) sim::SetAirframeValue(a, paths[j], x[j]);
  return a;
}

/// True when every x_j is in its key's range and the airframe with them passes every check
/// between keys (sim::AirframeVerdict): the points the fit may fly.
bool Feasible(const sim::Airframe& base, const std::vector<std::string>& paths, const std::vector<double>& x) {
  for (std::size_t j = 0; j < paths.size(); ++j) {
    if (!sim::AirframeKeyInfo(paths[j]).Accepts(x[j])) return false;
  }
  return !sim::AirframeVerdict(WithValues(base, paths, x));
}

std::vector<double> MeanPowers(const std::vector<sim::SteadyFlightResult>& flights) {
  std::vector<double> out;
  for (const sim::SteadyFlightResult& f : flights) out.push_back(f.mean_power_w);
  return out;
}

std::string Residuals(const std::vector<std::string>& regimes, const std::vector<double>& r) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(2) << std::showpos;
  for (std::size_t i = 0; i < r.size(); ++i) out << (i ? " " : "") << regimes[i] << " " << r[i];
  return out.str();
}

}  // namespace

CLI::App* AddCalibrateCommand(CLI::App& app, CalibrateOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "Fit an airframe's free parameters to the hover, climb and level-flight power targets");
  cmd->add_option("--airframe", o.airframe, "Airframe name (paper-quad) or YAML file")->capture_default_str();
  cmd->add_option("--out", o.out, "Calibrated airframe YAML to write (its directory is created if missing)")
      ->required();
  cmd->add_option("--report", o.report, "calibration.json path (default: calibration.json beside --out)");
  cmd->add_option("--physics-hz", o.physics_hz, "Physics rate of the flights [Hz]")
      ->check(CLI::Range(50.0, 10000.0))
      ->capture_default_str();
  return cmd;
}

void RunCalibrate(const CalibrateOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  // Read and check every input before anything is flown or written.
  const io::AirframeSource source = io::ReadAirframeSource(o.airframe);
  const sim::Airframe airframe = io::ParseAirframe(source.text, source.label);
  const std::vector<std::string>& free = airframe.calibration.free;
  if (free.empty()) {
    throw core::InputError(source.label, 0, "calibration.free", "lists no parameter to fit");
  }
  const std::filesystem::path out(o.out);
  if (std::filesystem::is_directory(out)) throw core::InputError(o.out, 0, "--out", "is a directory; give a file");
  const std::filesystem::path report =
      o.report.empty() ? out.parent_path() / kReportName : std::filesystem::path(o.report);
  if (std::filesystem::is_directory(report)) {
    throw core::InputError(report.string(), 0, "--report", "is a directory; give a file");
  }

  sim::SteadyFlightSettings settings;
  settings.physics_hz = o.physics_hz;
  optimizer::CalibrationProblem problem;
  for (int i = 0; i < sim::kCalibrationRegimes; ++i) {
    const auto regime = static_cast<sim::CalibrationRegime>(i);
    problem.regimes.emplace_back(sim::RegimeName(regime));
    problem.targets_w.push_back(sim::RegimeTarget_w(airframe, regime));
  }
  for (const std::string& path : free) {
    const double start = sim::AirframeValue(airframe, path);
    if (start == 0.0) {
      throw core::InputError(source.label, 0, path,
                             "is 0; the fit scales each key calibration.free names by its start value, so it must "
                             "start non-zero");
    }
    problem.unknowns.push_back({path, start});
  }
  problem.feasible = [&](const std::vector<double>& x) { return Feasible(airframe, free, x); };
  problem.model = [&](const std::vector<double>& x) {
    return sim::ModelCalibrationPowers_w(WithValues(airframe, free, x));
  };
  problem.measure = [&](const std::vector<double>& x) {
    return MeanPowers(sim::FlyCalibrationRegimes(WithValues(airframe, free, x), settings));
  };
  optimizer::CalibrationOptions options;
  options.progress = [&](const optimizer::CalibrationProgress& p) {
    std::cerr << "  " << p.stage << " iteration " << p.iteration << " (" << p.evaluations
              << (p.stage == "model" ? " evaluations" : " x 3 flights") << "): residuals "
              << Residuals(problem.regimes, p.residuals) << "; " << std::setprecision(9);
    for (std::size_t j = 0; j < p.x.size(); ++j) std::cerr << (j ? ", " : "") << free[j] << " " << p.x[j];
    std::cerr << "\n";
  };

  std::cerr << "firetrack calibrate: " << airframe.name << " (" << source.label << "), fitting ";
  for (std::size_t j = 0; j < free.size(); ++j) std::cerr << (j ? ", " : "") << free[j];
  std::cerr << " to hover " << problem.targets_w[0] << " W, climb " << problem.targets_w[1] << " W, level "
            << problem.targets_w[2] << " W; " << settings.physics_hz << " Hz, settle " << settings.settle_s
            << " s, average " << settings.window_s << " s\n";
  const optimizer::CalibrationFit fit = optimizer::FitCalibration(problem, options);

  // The calibrated airframe, flown once more for the report's diagnostics (deterministic:
  // the same powers as the fit's last point).
  const sim::Airframe calibrated = WithValues(airframe, free, fit.fitted);
  const std::vector<sim::SteadyFlightResult> flights = sim::FlyCalibrationRegimes(calibrated, settings);
  const std::vector<double> model_w = sim::ModelCalibrationPowers_w(calibrated);
  io::CalibrationRecord record;
  record.airframe_in = source.label;
  record.airframe_out = out.string();
  record.physics_hz = settings.physics_hz;
  record.settle_s = settings.settle_s;
  record.window_s = settings.window_s;
  record.tolerance = options.tolerance;
  for (int i = 0; i < sim::kCalibrationRegimes; ++i) {
    const sim::SteadyFlightResult& f = flights[static_cast<std::size_t>(i)];
    const double target = problem.targets_w[static_cast<std::size_t>(i)];
    record.regimes.push_back({problem.regimes[static_cast<std::size_t>(i)], f.v_sp_W, target, f.mean_power_w,
                              (f.mean_power_w - target) / target, model_w[static_cast<std::size_t>(i)],
                              f.mean_v_WB, f.mean_tilt_rad * kDegPerRad, f.mean_rotor_speed_rad_s});
  }
  std::vector<io::AirframeValue> values;
  std::ostringstream comment;
  comment << std::setprecision(9);
  for (std::size_t j = 0; j < free.size(); ++j) {
    const std::string& key = free[j];
    record.parameters.push_back({key, key, fit.start[j], fit.model_fit[j], fit.fitted[j]});
    values.push_back({key, fit.fitted[j]});
    comment << (j ? ", " : "") << key << " " << fit.start[j] << " -> " << fit.fitted[j];
  }
  comment << std::setprecision(6) << "; Bullet at " << settings.physics_hz << " Hz: hover " << flights[0].mean_power_w
          << " W, climb " << flights[1].mean_power_w << " W, level " << flights[2].mean_power_w << " W";
  record.model_iterations = fit.model_iterations;
  record.iterations = fit.iterations;
  record.flights = sim::kCalibrationRegimes * (fit.measurements + 1);

  const std::string text = io::RewriteAirframeValues(source.text, source.label, values, comment.str());
  try {
    io::ParseAirframe(text, out.string());  // the written file must read back
  } catch (const core::InputError& e) {
    throw core::RunError(std::string("the calibrated airframe does not read back: ") + e.what());
  }
  if (!out.parent_path().empty()) io::EnsureDirectory(out.parent_path());
  if (!report.parent_path().empty()) io::EnsureDirectory(report.parent_path());
  io::WriteFileAtomic(out, text);
  record.wall_time_s = SecondsSince(start);
  io::WriteFileAtomic(report, io::CalibrationJson(record));
  std::cerr << "  fitted in " << fit.iterations << " iterations, " << record.flights << " flights, "
            << record.wall_time_s << " s; residuals "
            << Residuals(problem.regimes, fit.residuals) << "\n  wrote " << out.string() << ", " << report.string()
            << "\n";
}

}  // namespace firetrack::app
