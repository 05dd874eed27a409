#include "replay/replay_input.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/param_table.hpp"
#include "core/text.hpp"
#include "config/input_file.hpp"

namespace firetrack::replay {

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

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

// metrics.json: the keys a replay needs, each checked for its type and range.
class MetricsJson {
 public:
  MetricsJson(std::string file, const std::string& text) : file_(std::move(file)) {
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

  sim::RunMetrics Read() const {
    sim::RunMetrics m;
    m.scenario = String(j_, "scenario", "scenario");
    m.uav_count = Integer(j_, "uav_count", "uav_count", 1, 200);
    m.steps = Integer(j_, "steps", "steps", 1, 1000000);
    m.dt_s = Number(j_, "dt_s", "dt_s", 1e-6, 1e6);
    const std::string dynamics = String(j_, "dynamics", "dynamics");
    const std::string energy = String(j_, "energy_model", "energy_model");
    if (!sim::ParseDynamics(dynamics)) throw core::InputError(file_, 0, "dynamics", "expected kinematic or rigid-body, got " + core::Printable(dynamics));
    if (!sim::ParseEnergyModel(energy)) throw core::InputError(file_, 0, "energy_model", "expected idealised or physical, got " + core::Printable(energy));
    m.dynamics = *sim::ParseDynamics(dynamics);
    m.energy_model = *sim::ParseEnergyModel(energy);
    if (m.dynamics == sim::Dynamics::kRigidBody) m.airframe = String(j_, "airframe", "airframe");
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

// trajectory.csv, column by name.
class TrajectoryCsv {
 public:
  TrajectoryCsv(std::string file, std::string text) : file_(std::move(file)), text_(std::move(text)) {}

  std::vector<sim::TrajectorySample> Read(const sim::RunMetrics& m, bool& tilt, bool& idealised) {
    std::vector<std::string_view> header = SplitLine();
    for (std::size_t c = 0; c < header.size(); ++c) {
      const auto [at, fresh] = columns_.emplace(std::string(header[c]), c);
      if (!fresh) {
        throw core::InputError(file_, 1, std::string(header[c]),
                               "column named twice in the header (columns " + std::to_string(at->second + 1) + " and " +
                                   std::to_string(c + 1) + ")");
      }
    }
    const std::array<const char*, 12> required = {"step", "uav", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps",
                                                  "energy_j", "vx_sp_mps", "vy_sp_mps", "vz_sp_mps"};
    for (const char* name : required) {
      if (!columns_.count(name)) throw core::InputError(file_, 1, name, "column missing from the header");
    }
    tilt = columns_.count("tilt_deg") > 0;
    idealised = columns_.count("energy_idealised_j") > 0;
    const std::size_t rows = static_cast<std::size_t>(m.steps) * static_cast<std::size_t>(m.uav_count);
    // The claim is checked against the text before anything is sized by it: each row is a line.
    const std::size_t from = std::min(pos_, text_.size());  // past the end when the header had no newline
    const auto lines = static_cast<std::size_t>(std::count(text_.begin() + static_cast<std::ptrdiff_t>(from), text_.end(), '\n')) +
                       (from == text_.size() || text_.back() == '\n' ? 0 : 1);
    if (rows > lines) {
      throw core::InputError(file_, 0, "", "has at most " + std::to_string(lines) + " rows; metrics.json's " +
                                               std::to_string(m.steps) + " steps x " + std::to_string(m.uav_count) +
                                               " UAVs need " + std::to_string(rows));
    }
    physical_ = m.energy_model == sim::EnergyModel::kPhysical;
    std::vector<sim::TrajectorySample> out;
    out.reserve(rows);
    while (pos_ < text_.size()) {
      fields_ = SplitLine();
      if (fields_.size() == 1 && fields_[0].empty()) continue;  // a blank line (the file's end)
      if (fields_.size() != header.size()) {
        throw core::InputError(file_, line_, "", "expected " + std::to_string(header.size()) + " fields, got " +
                                                     std::to_string(fields_.size()));
      }
      out.push_back(Row(tilt, idealised));
      const sim::TrajectorySample& t = out.back();
      const std::size_t r = out.size() - 1;
      if (r >= rows || t.step != static_cast<int>(r / m.uav_count) || t.uav != static_cast<int>(r % m.uav_count)) {
        throw core::InputError(file_, line_, "step", "row is step " + std::to_string(t.step) + ", UAV " + std::to_string(t.uav) +
                                                         "; expected " + std::to_string(m.steps) + " steps x " +
                                                         std::to_string(m.uav_count) + " UAVs (metrics.json), step-major");
      }
    }
    if (out.size() != rows) {
      throw core::InputError(file_, line_, "", "has " + std::to_string(out.size()) + " rows; metrics.json's " +
                                                   std::to_string(m.steps) + " steps x " + std::to_string(m.uav_count) +
                                                   " UAVs need " + std::to_string(rows));
    }
    return out;
  }

 private:
  std::vector<std::string_view> SplitLine() {
    ++line_;
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    std::string_view line(text_.data() + pos_, end - pos_);
    pos_ = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      fields.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    return fields;
  }

  double Number(const char* column) const {
    const std::string_view f = fields_[columns_.at(column)];
    double v = 0.0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec != std::errc() || end != f.data() + f.size()) {
      throw core::InputError(file_, line_, column, "expected a number, got " + core::Printable(std::string(f)));
    }
    return v;
  }
  double Finite(const char* column) const {
    const double v = Number(column);
    if (!std::isfinite(v)) throw core::InputError(file_, line_, column, "expected a finite number");
    return v;
  }
  core::Vec3 Vec(const char* x, const char* y, const char* z) const { return {Finite(x), Finite(y), Finite(z)}; }
  double Optional(const char* column) const {
    return columns_.count(column) ? Number(column) : std::numeric_limits<double>::quiet_NaN();
  }

  sim::TrajectorySample Row(bool tilt, bool idealised) const {
    sim::TrajectorySample t{};
    const double step = Finite("step"), uav = Finite("uav");
    if (step != std::floor(step) || uav != std::floor(uav) || step < 0 || uav < 0 || step > 1e9 || uav > 1e9) {
      throw core::InputError(file_, line_, "step", "step and uav must be non-negative integers");
    }
    t.step = static_cast<int>(step);
    t.uav = static_cast<int>(uav);
    t.p_WB = Vec("x_m", "y_m", "z_m");
    t.v_WB = Vec("vx_mps", "vy_mps", "vz_mps");
    t.v_sp_W = Vec("vx_sp_mps", "vy_sp_mps", "vz_sp_mps");
    t.energy_j = Finite("energy_j");
    // Optional columns (older runs lack them); where present, finite, but an idealised run's
    // voltage, which it writes as nan.
    t.power_w = columns_.count("power_w") ? Finite("power_w") : Optional("power_w");
    t.soc = columns_.count("soc") ? Finite("soc") : Optional("soc");
    t.voltage_v = columns_.count("voltage_v") && physical_ ? Finite("voltage_v") : Optional("voltage_v");
    t.tilt_rad = tilt ? Finite("tilt_deg") * kRadPerDeg : 0.0;
    t.energy_idealised_j = idealised ? Finite("energy_idealised_j") : t.energy_j;
    return t;
  }

  std::string file_;
  std::string text_;
  std::size_t pos_ = 0;
  bool physical_ = false;  // the run's energy model is physical: its voltage is finite
  int line_ = 0;
  std::map<std::string, std::size_t> columns_;
  std::vector<std::string_view> fields_;
};

}  // namespace

RecordedRun ParseRecordedRun(const std::string& metrics_text, const std::string& metrics_file,
                             std::string trajectory_text, const std::string& trajectory_file) {
  RecordedRun run;
  run.metrics = MetricsJson(metrics_file, metrics_text).Read();
  TrajectoryCsv csv(trajectory_file, std::move(trajectory_text));
  run.trajectory = csv.Read(run.metrics, run.tilt_recorded, run.idealised_recorded);
  return run;
}

RecordedRun ReadRecordedRun(const std::filesystem::path& dir) {
  const std::string metrics_file = (dir / "metrics.json").string();
  const std::string trajectory_file = (dir / "trajectory.csv").string();
  // metrics.json is read and checked before trajectory.csv is read: its faults are named first.
  RecordedRun run;
  run.metrics = MetricsJson(metrics_file, config::ReadInputFile(metrics_file)).Read();
  TrajectoryCsv csv(trajectory_file, config::ReadInputFile(trajectory_file, "", kMaxTrajectoryBytes));
  run.trajectory = csv.Read(run.metrics, run.tilt_recorded, run.idealised_recorded);
  return run;
}

}  // namespace firetrack::replay
