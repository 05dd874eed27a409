#include "output/metrics_json.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/param_table.hpp"
#include "core/text.hpp"
#include "sim/scenario.hpp"

namespace firetrack::output {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// JSON has no infinity or NaN: write them as null.
nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

// The bounds of a scenario key (sim::ScenarioSchema): what a run's metrics.json can hold.
int KeyLo(std::string_view path) { return static_cast<int>(sim::ScenarioSchema().Find(path)->range.lo); }
int KeyHi(std::string_view path) { return static_cast<int>(sim::ScenarioSchema().Find(path)->range.hi); }

// nlohmann::json's what() without its "[json.exception.NAME.ID] " tag and a parse error's
// "parse error at line L, column C: " (the message gives the line itself).
std::string LibraryReason(std::string_view what) {
  if (what.starts_with("[json.exception.")) {
    const std::size_t close = what.find("] ");
    if (close != std::string_view::npos) what.remove_prefix(close + 2);
  }
  if (what.starts_with("parse error")) {
    const std::size_t colon = what.find(": ");
    if (colon != std::string_view::npos) what.remove_prefix(colon + 2);
  }
  return std::string(what);
}

// fire::FireDigest's form: "fnv1a64:" and 16 lower-case hex digits.
bool IsFireDigest(std::string_view s) {
  constexpr std::string_view kPrefix = "fnv1a64:";
  constexpr std::size_t kDigits = 16;
  if (!s.starts_with(kPrefix) || s.size() != kPrefix.size() + kDigits) return false;
  return std::all_of(s.begin() + static_cast<std::ptrdiff_t>(kPrefix.size()), s.end(),
                     [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

// metrics.json: the keys a replay needs, each checked for its type and range.
class MetricsReader {
 public:
  MetricsReader(std::string file, const std::string& text) : file_(std::move(file)) {
    try {
      j_ = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
      // The line of the byte where parsing stopped, and the library's reason without its
      // "[json.exception.parse_error.101] parse error at line L, column C: " prefix.
      const std::size_t at = std::min<std::size_t>(e.byte, text.size());
      const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
      throw core::InputError(file_, line, "", "not valid JSON: " + LibraryReason(e.what()));
    } catch (const nlohmann::json::exception& e) {  // out_of_range for 1e400
      throw core::InputError(file_, 0, "", "not valid JSON: " + LibraryReason(e.what()));
    }
    if (!j_.is_object()) throw core::InputError(file_, 0, "", "expected a JSON object");
  }

  const nlohmann::json& At(const nlohmann::json& parent, const std::string& key, const std::string& path) const {
    if (!parent.contains(key)) throw core::InputError(file_, 0, path, "missing (a metrics.json written by firetrack simulate has it)");
    return parent.at(key);
  }
  double Number(const nlohmann::json& parent, const std::string& key, const std::string& path, double lo, double hi) const {
    const nlohmann::json& v = At(parent, key, path);
    if (!v.is_number() || !(v.get<double>() >= lo && v.get<double>() <= hi)) {
      throw core::InputError(file_, 0, path, "expected a number in [" + core::FormatNumber(lo) + ", " +
                                                 core::FormatNumber(hi) + "], got " + core::Printable(v.dump()));
    }
    return v.get<double>();
  }
  int Integer(const nlohmann::json& parent, const std::string& key, const std::string& path, int lo, int hi) const {
    const double v = Number(parent, key, path, lo, hi);
    if (v != std::floor(v)) throw core::InputError(file_, 0, path, "expected an integer, got " + core::FormatNumber(v));
    return static_cast<int>(v);
  }
  std::string String(const nlohmann::json& parent, const std::string& key, const std::string& path) const {
    const nlohmann::json& v = At(parent, key, path);
    if (!v.is_string()) throw core::InputError(file_, 0, path, "expected a string, got " + core::Printable(v.dump()));
    return v.get<std::string>();
  }

  // The optional provenance keys (older run directories lack them).
  RunProvenance ReadProvenance() const {
    RunProvenance p;
    if (j_.contains("gains_file")) p.gains_file = String(j_, "gains_file", "gains_file");
    if (j_.contains("fire_history_s")) {
      p.fire_history_s = Number(j_, "fire_history_s", "fire_history_s", 0, std::numeric_limits<double>::max());
    }
    if (j_.contains("fire_digest")) {
      p.fire_digest = String(j_, "fire_digest", "fire_digest");
      if (!IsFireDigest(p.fire_digest)) {
        throw core::InputError(file_, 0, "fire_digest", "expected \"fnv1a64:\" and 16 lower-case hex digits, got " +
                                                            core::Printable(j_.at("fire_digest").dump()));
      }
    }
    return p;
  }

  sim::RunMetrics Read() const {
    sim::RunMetrics m;
    m.scenario = String(j_, "scenario", "scenario");
    m.uav_count = Integer(j_, "uav_count", "uav_count", KeyLo("fleet.uav_count"), KeyHi("fleet.uav_count"));
    m.steps = Integer(j_, "steps", "steps", KeyLo("steps"), KeyHi("steps"));
    m.dt_s = Number(j_, "dt_s", "dt_s", 1e-6, 1e6);
    const std::string dynamics = String(j_, "dynamics", "dynamics");
    const std::string energy = String(j_, "energy_model", "energy_model");
    if (!sim::ParseDynamics(dynamics)) throw core::InputError(file_, 0, "dynamics", "expected kinematic or rigid-body, got " + core::Printable(dynamics));
    if (!sim::ParseEnergyModel(energy)) throw core::InputError(file_, 0, "energy_model", "expected idealised or physical, got " + core::Printable(energy));
    m.dynamics = *sim::ParseDynamics(dynamics);
    m.energy_model = *sim::ParseEnergyModel(energy);
    if (m.dynamics == sim::Dynamics::kRigidBody) m.airframe = String(j_, "airframe", "airframe");
    if (j_.contains("field_mode")) {  // runs before the field modes were paper-field runs
      const std::string field = String(j_, "field_mode", "field_mode");
      if (!sim::ParseFieldMode(field)) throw core::InputError(file_, 0, "field_mode", "expected paper or smooth, got " + core::Printable(field));
      m.field_mode = *sim::ParseFieldMode(field);
    }
    m.coverage_final = Number(j_, "coverage_final", "coverage_final", 0, 1);
    m.coverage_mean = Number(j_, "coverage_mean", "coverage_mean", 0, 1);
    m.energy_remaining = Number(j_, "energy_remaining", "energy_remaining", 0, 1);
    m.collisions = Integer(j_, "collisions", "collisions", 0, std::numeric_limits<int>::max());
    m.crashed = Integer(j_, "crashed", "crashed", 0, m.uav_count);
    const nlohmann::json& per_uav = At(j_, "per_uav", "per_uav");
    if (!per_uav.is_array() || static_cast<int>(per_uav.size()) != m.uav_count) {
      throw core::InputError(file_, 0, "per_uav", "expected a list of uav_count = " + std::to_string(m.uav_count) + " entries");
    }
    for (std::size_t i = 0; i < per_uav.size(); ++i) {
      const std::string path = "per_uav[" + std::to_string(i) + "].";
      sim::UavSummary u;
      u.energy_initial_j = Number(per_uav[i], "energy_initial_j", path + "energy_initial_j", 0, 1e12);
      u.crashed_step = Integer(per_uav[i], "crashed_step", path + "crashed_step", -1, m.steps - 1);
      u.crashed = u.crashed_step >= 0;
      m.per_uav.push_back(u);
    }
    return m;
  }

 private:
  std::string file_;
  nlohmann::json j_;
};

}  // namespace

std::string MetricsJson(const sim::RunMetrics& m, const core::Gains& gains,
                        const RunProvenance& provenance) {
  nlohmann::ordered_json j;
  j["scenario"] = core::EscapeInvalidUtf8(m.scenario);
  j["uav_count"] = m.uav_count;
  j["steps"] = m.steps;
  j["dt_s"] = m.dt_s;
  j["dynamics"] = sim::DynamicsName(m.dynamics);
  j["energy_model"] = sim::EnergyModelName(m.energy_model);
  j["coverage_final"] = m.coverage_final;
  j["coverage_mean"] = m.coverage_mean;
  j["coverage_points_final"] = m.coverage_points_final;
  j["energy_remaining"] = m.energy_remaining;
  j["energy_remaining_idealised"] = m.energy_remaining_idealised;
  j["energy_remaining_physical"] = Number(m.energy_remaining_physical);
  j["energy_remaining_uncrashed"] = m.energy_remaining_uncrashed;
  j["field_mode"] = sim::FieldModeName(m.field_mode);
  j["replicate"] = m.replicate;
  j["mean_power_w"] = m.mean_power_w;
  j["collisions"] = m.collisions;
  j["crashed"] = m.crashed;
  j["min_separation_m"] = Number(m.min_separation_m);
  j["distance_flown_m"] = m.distance_flown_m;
  j["tracking_error_mps"] = m.tracking_error_mps;
  j["max_tilt_deg"] = m.max_tilt_rad * kDegPerRad;
  j["time_outside_aoi_s"] = m.time_outside_aoi_s;
  j["setpoint_reversal_fraction"] = m.setpoint_reversal_fraction;
  j["setpoint_saturation_fraction"] = m.setpoint_saturation_fraction;
  j["tilt_p50_deg"] = m.tilt_p50_rad * kDegPerRad;
  j["tilt_p90_deg"] = m.tilt_p90_rad * kDegPerRad;
  j["steady_power_w"] = Number(m.steady_power_w);
  j["unsteady_power_w"] = Number(m.unsteady_power_w);
  if (m.dynamics == sim::Dynamics::kRigidBody) {
    j["physics_hz"] = m.physics_hz;
    j["airframe"] = core::EscapeInvalidUtf8(m.airframe);
    const sim::TurbulenceSummary& t = m.turbulence;
    j["turbulence"] = {{"level", t.level()}, {"w20_mps", t.w20_mps},
                       {"at_height_m", t.height_m},     {"length_u_m", t.length_u_m},
                       {"length_v_m", t.length_u_m},    {"length_w_m", t.length_w_m},
                       {"sigma_u_mps", t.sigma_u_mps}, {"sigma_v_mps", t.sigma_u_mps},
                       {"sigma_w_mps", t.sigma_w_mps}};
  }
  j["wall_time_s"] = m.wall_time_s;
  j["fire_history_s"] = provenance.fire_history_s;
  j["gains_file"] = core::EscapeInvalidUtf8(provenance.gains_file);  // a file name need not be UTF-8
  j["gains"] = {{"c", gains.c}, {"e", gains.e}};
  nlohmann::ordered_json per_uav = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < m.per_uav.size(); ++i) {
    const sim::UavSummary& u = m.per_uav[i];
    const core::Vec3& p = u.final_state.p_WB;
    per_uav.push_back({{"uav", i},
                       {"energy_initial_j", u.energy_initial_j},
                       {"energy_remaining_j", u.energy_remaining_j},
                       {"distance_m", u.distance_m},
                       {"time_outside_aoi_s", u.time_outside_aoi_s},
                       {"crashed", u.crashed},
                       {"crashed_step", u.crashed_step},
                       {"crash_cause", core::CrashCauseName(u.crash_cause)},
                       {"tracking_error_mps", u.tracking_error_mps},
                       {"max_tilt_deg", u.max_tilt_rad * kDegPerRad},
                       {"mean_power_w", u.mean_power_w},
                       {"steady_power_w", Number(u.steady_power_w)},
                       {"unsteady_power_w", Number(u.unsteady_power_w)},
                       {"setpoint_reversal_fraction", u.setpoint_reversal_fraction},
                       {"setpoint_saturation_fraction", u.setpoint_saturation_fraction},
                       {"soc_final", Number(u.soc_final)},
                       {"battery_losses_j", u.battery_losses_j},
                       {"battery_empty_cause", energy::BatteryEmptyCauseName(u.battery_empty_cause)},
                       {"final_position_m", {p.x(), p.y(), p.z()}}});
  }
  j["per_uav"] = std::move(per_uav);
  // Added after the keys before it (docs/outputs.md); only where the run's fire is known.
  if (!provenance.fire_digest.empty()) j["fire_digest"] = provenance.fire_digest;
  return j.dump(2) + "\n";
}

sim::RunMetrics ReadMetricsJson(const std::string& text, const std::string& file) { return MetricsReader(file, text).Read(); }

sim::RunMetrics ReadMetricsJson(const std::string& text, const std::string& file, RunProvenance& provenance) {
  const MetricsReader reader(file, text);
  sim::RunMetrics m = reader.Read();
  provenance = reader.ReadProvenance();
  return m;
}

}  // namespace firetrack::output
