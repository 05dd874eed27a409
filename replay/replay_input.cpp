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
#include "output/metrics_json.hpp"

namespace firetrack::replay {

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
// The shaped velocity setpoint's columns (x, y, z), optional: runs before them lack all three.
constexpr std::array<const char*, 3> kShapedColumns = {"vx_shaped_mps", "vy_shaped_mps", "vz_shaped_mps"};

// trajectory.csv, column by name.
class TrajectoryCsv {
 public:
  TrajectoryCsv(std::string file, std::string text) : file_(std::move(file)), text_(std::move(text)) {}

  std::vector<sim::TrajectorySample> Read(const sim::RunMetrics& m, bool& tilt, bool& idealised, bool& shaped) {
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
    // The shaped setpoint's three columns come together (an older run has none of them).
    shaped = false;
    for (const char* name : kShapedColumns) shaped = shaped || columns_.count(name) > 0;
    for (const char* name : kShapedColumns) {
      if (shaped && !columns_.count(name)) {
        throw core::InputError(file_, 1, name, "column missing from the header (the other shaped-setpoint columns are there)");
      }
    }
    shaped_ = shaped;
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
    t.v_shaped_W = shaped_ ? Vec(kShapedColumns[0], kShapedColumns[1], kShapedColumns[2]) : t.v_sp_W;
    return t;
  }

  std::string file_;
  std::string text_;
  std::size_t pos_ = 0;
  bool physical_ = false;  // the run's energy model is physical: its voltage is finite
  bool shaped_ = false;    // the file has the shaped setpoint's columns
  int line_ = 0;
  std::map<std::string, std::size_t> columns_;
  std::vector<std::string_view> fields_;
};

// metrics.json's metrics and the provenance a replay checks against.
void ReadMetrics(const std::string& text, const std::string& file, RecordedRun& run) {
  output::RunProvenance provenance;
  run.metrics = output::ReadMetricsJson(text, file, provenance);
  run.fire_digest = std::move(provenance.fire_digest);
  run.gains_file = std::move(provenance.gains_file);
}

}  // namespace

RecordedRun ParseRecordedRun(const std::string& metrics_text, const std::string& metrics_file,
                             std::string trajectory_text, const std::string& trajectory_file) {
  RecordedRun run;
  ReadMetrics(metrics_text, metrics_file, run);
  TrajectoryCsv csv(trajectory_file, std::move(trajectory_text));
  run.trajectory = csv.Read(run.metrics, run.tilt_recorded, run.idealised_recorded, run.shaped_recorded);
  return run;
}

RecordedRun ReadRecordedRun(const std::filesystem::path& dir) {
  const std::string metrics_file = (dir / "metrics.json").string();
  const std::string trajectory_file = (dir / "trajectory.csv").string();
  // metrics.json is read and checked before trajectory.csv is read: its faults are named first.
  RecordedRun run;
  ReadMetrics(config::ReadInputFile(metrics_file), metrics_file, run);
  TrajectoryCsv csv(trajectory_file, config::ReadInputFile(trajectory_file, "", kMaxTrajectoryBytes));
  run.trajectory = csv.Read(run.metrics, run.tilt_recorded, run.idealised_recorded, run.shaped_recorded);
  return run;
}

}  // namespace firetrack::replay
