#include "output/calibration_output.hpp"

#include <iomanip>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/text.hpp"
#include "config/airframe_writer.hpp"
#include "output/atomic_file.hpp"

namespace firetrack::output {
namespace {

nlohmann::ordered_json Vec(const core::Vec3& v) { return nlohmann::ordered_json::array({v.x(), v.y(), v.z()}); }

}  // namespace

std::string CalibrationJson(const CalibrationRecord& r) {
  nlohmann::ordered_json j;
  j["mode"] = r.mode;
  j["airframe_in"] = core::EscapeInvalidUtf8(r.airframe_in);  // file names need not be UTF-8
  j["airframe_out"] = r.airframe_out.empty() ? nlohmann::ordered_json()
                                              : nlohmann::ordered_json(core::EscapeInvalidUtf8(r.airframe_out));
  j["physics_hz"] = r.physics_hz;
  j["settle_s"] = r.settle_s;
  j["window_s"] = r.window_s;
  j["tolerance"] = r.tolerance;
  nlohmann::ordered_json targets, achieved, residuals, model;
  nlohmann::ordered_json regimes = nlohmann::ordered_json::array();
  for (const CalibrationRegimeRecord& g : r.regimes) {
    targets[g.name] = g.target_w;
    achieved[g.name] = g.achieved_w;
    residuals[g.name] = g.residual;
    model[g.name] = g.model_w;
    regimes.push_back({{"name", g.name},
                       {"setpoint_mps", Vec(g.setpoint_mps)},
                       {"target_w", g.target_w},
                       {"achieved_w", g.achieved_w},
                       {"residual", g.residual},
                       {"model_w", g.model_w},
                       {"mean_velocity_mps", Vec(g.mean_velocity_mps)},
                       {"mean_tilt_deg", g.mean_tilt_deg},
                       {"mean_rotor_speed_rad_s", g.mean_rotor_speed_rad_s}});
  }
  j["targets_w"] = targets;
  j["achieved_w"] = achieved;
  j["residuals"] = residuals;
  j["model_w"] = model;
  j["regimes"] = regimes;
  nlohmann::ordered_json parameters = nlohmann::ordered_json::array();
  nlohmann::ordered_json fitted = nlohmann::ordered_json::object();
  for (const CalibrationParameterRecord& p : r.parameters) {
    parameters.push_back(
        {{"name", p.name}, {"key", p.key}, {"before", p.before}, {"model_fit", p.model_fit}, {"after", p.after}});
    fitted[p.name] = p.after;
  }
  j["parameters"] = parameters;
  j["fitted"] = fitted;
  j["model_iterations"] = r.model_iterations;
  j["iterations"] = r.iterations;
  j["flights"] = r.flights;
  j["pack"] = {{"stored_energy_j", r.pack.stored_energy_j},
               {"specific_energy_wh_per_kg", r.pack.specific_energy_wh_per_kg},
               {"specific_energy_assumed", r.pack.assumed},
               {"coupled", r.pack.coupled},
               {"pack_mass_kg", r.pack.pack_mass_kg},
               {"take_off_mass_kg", r.pack.take_off_mass_kg},
               {"pack_share", r.pack.share()}};
  j["warnings"] = r.warnings;
  j["wall_time_s"] = r.wall_time_s;
  return j.dump(2) + "\n";
}

namespace {

// The record of a fit, or of a check when c.fit is nullptr (then `out` is empty).
CalibrationRecord Record(const CalibrationOutcome& c, const std::filesystem::path& out) {
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;
  CalibrationRecord record;
  record.mode = c.fit != nullptr ? "fit" : "check";
  record.airframe_in = c.source->label;
  record.airframe_out = out.string();
  record.physics_hz = c.settings.physics_hz;
  record.settle_s = c.settings.settle_s;
  record.window_s = c.settings.window_s;
  record.tolerance = c.options.tolerance;
  for (std::size_t i = 0; i < c.flights.size(); ++i) {
    const sim::SteadyFlightResult& f = c.flights[i];
    const double target = c.problem->targets_w[i];
    record.regimes.push_back({c.problem->regimes[i], f.v_sp_W, target, f.mean_power_w,
                              (f.mean_power_w - target) / target, c.model_w[i], f.mean_v_WB,
                              f.mean_tilt_rad * kDegPerRad, f.mean_rotor_speed_rad_s});
  }
  record.pack = c.pack;
  if (const std::string warning = sim::PackMassWarning(c.pack); !warning.empty()) record.warnings.push_back(warning);
  record.wall_time_s = c.wall_time_s;
  record.flights = sim::kCalibrationRegimes;
  if (c.fit == nullptr) return record;
  const optimizer::CalibrationFit& fit = *c.fit;
  for (std::size_t j = 0; j < c.free.size(); ++j) {
    record.parameters.push_back({c.free[j], c.free[j], fit.start[j], fit.model_fit[j], fit.fitted[j]});
  }
  record.model_iterations = fit.model_iterations;
  record.iterations = fit.iterations;
  record.flights = sim::kCalibrationRegimes * (fit.measurements + 1);
  return record;
}

// The input airframe's text with the fitted values and the comment line that says so.
std::string CalibratedText(const CalibrationOutcome& c) {
  std::vector<config::AirframeValue> values;
  std::ostringstream comment;
  comment << std::setprecision(9);
  for (std::size_t j = 0; j < c.free.size(); ++j) {
    values.push_back({c.free[j], c.fit->fitted[j]});
    comment << (j ? ", " : "") << c.free[j] << " " << c.fit->start[j] << " -> " << c.fit->fitted[j];
  }
  comment << std::setprecision(6) << "; Bullet at " << c.settings.physics_hz << " Hz: hover "
          << c.flights[0].mean_power_w << " W, climb " << c.flights[1].mean_power_w << " W, level "
          << c.flights[2].mean_power_w << " W";
  return config::RewriteAirframeValues(c.source->text, c.source->label, values, comment.str());
}

}  // namespace

CalibrationRecord WriteCalibration(const CalibrationOutcome& c, const std::filesystem::path& out,
                                   const std::filesystem::path& report, const std::filesystem::path& write_out,
                                   const std::filesystem::path& write_report) {
  const std::string text = CalibratedText(c);
  try {
    config::ParseAirframe(text, out.string());  // the written file must read back
  } catch (const core::InputError& e) {
    throw core::RunError(std::string("the calibrated airframe does not read back: ") + e.what());
  }
  const CalibrationRecord record = Record(c, out);
  const std::filesystem::path& to_out = write_out.empty() ? out : write_out;
  const std::filesystem::path& to_report = write_report.empty() ? report : write_report;
  if (!to_out.parent_path().empty()) EnsureDirectory(to_out.parent_path());
  if (!to_report.parent_path().empty()) EnsureDirectory(to_report.parent_path());
  WriteFileAtomic(to_out, text);
  WriteFileAtomic(to_report, CalibrationJson(record));
  return record;
}

CalibrationRecord WriteCalibrationCheck(const CalibrationOutcome& c, const std::filesystem::path& write_report) {
  const CalibrationRecord record = Record(c, {});
  if (write_report.empty()) return record;
  if (!write_report.parent_path().empty()) EnsureDirectory(write_report.parent_path());
  WriteFileAtomic(write_report, CalibrationJson(record));
  return record;
}

}  // namespace firetrack::output
