#include "replay/replay.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/text.hpp"
#include "fire/farsite_fire.hpp"
#include "output/atomic_file.hpp"
#include "replay/viewer_assets.hpp"

namespace firetrack::replay {

namespace {

static_assert(std::endian::native == std::endian::little, "the page reads little-endian typed arrays");

constexpr std::uint32_t kPageNeverBurnt = std::numeric_limits<std::uint32_t>::max();  // grid.first_burn
constexpr std::size_t kKeyframeEvery = 64;  // boundary frames kept whole; the others as changes
// The page's script, in the order it is inlined into one function (viewer/README.md).
constexpr std::array<std::string_view, 5> kScriptParts = {"data.js", "map.js", "charts.js", "export.js", "page.js"};

// Bytes of the base64 text of `raw` bytes.
constexpr std::size_t Base64Bytes(std::size_t raw) { return 4 * ((raw + 2) / 3); }

std::string Base64(const void* data, std::size_t size) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* b = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve(Base64Bytes(size));
  std::size_t i = 0;
  for (; i + 3 <= size; i += 3) {
    const std::uint32_t v = (std::uint32_t{b[i]} << 16) | (std::uint32_t{b[i + 1]} << 8) | b[i + 2];
    for (int s = 18; s >= 0; s -= 6) out.push_back(kAlphabet[(v >> s) & 63]);
  }
  if (i < size) {
    const std::uint32_t v = (std::uint32_t{b[i]} << 16) | (i + 1 < size ? std::uint32_t{b[i + 1]} << 8 : 0);
    out.push_back(kAlphabet[(v >> 18) & 63]);
    out.push_back(kAlphabet[(v >> 12) & 63]);
    out.push_back(i + 1 < size ? kAlphabet[(v >> 6) & 63] : '=');
    out.push_back('=');
  }
  return out;
}

template <class T>
std::string Base64(const std::vector<T>& v) {
  return Base64(v.data(), v.size() * sizeof(T));
}

// The steps K (1-based: K steps done) whose boundary the page keeps: 1, 1 + stride, ... and
// the last step.
std::vector<std::uint32_t> FrameSteps(int steps, int stride) {
  std::vector<std::uint32_t> frames;
  for (int k = 1; k <= steps; k += stride) frames.push_back(static_cast<std::uint32_t>(k));
  if (frames.back() != static_cast<std::uint32_t>(steps)) frames.push_back(static_cast<std::uint32_t>(steps));
  return frames;
}

void CheckSource(const ReplaySource& s) {
  const sim::RunMetrics& m = s.metrics;
  if (m.steps < 1 || m.uav_count < 1) throw std::invalid_argument("replay: a run needs steps >= 1 and UAVs >= 1");
  if (s.history.steps() < m.steps) throw std::invalid_argument("replay: the fire history is shorter than the run");
  if (static_cast<int>(m.per_uav.size()) != m.uav_count) throw std::invalid_argument("replay: per-UAV summaries missing");
  const std::size_t rows = static_cast<std::size_t>(m.steps) * static_cast<std::size_t>(m.uav_count);
  if (s.trajectory.size() != rows) {
    throw std::invalid_argument("replay: the trajectory has " + std::to_string(s.trajectory.size()) + " rows, " +
                                std::to_string(m.steps) + " steps x " + std::to_string(m.uav_count) +
                                " UAVs need " + std::to_string(rows));
  }
  for (std::size_t r = 0; r < rows; ++r) {
    const sim::TrajectorySample& t = s.trajectory[r];
    if (t.step != static_cast<int>(r) / m.uav_count || t.uav != static_cast<int>(r) % m.uav_count) {
      throw std::invalid_argument("replay: trajectory row " + std::to_string(r) + " is step " + std::to_string(t.step) +
                                  ", UAV " + std::to_string(t.uav) + "; rows must be step-major, UAVs in order");
    }
  }
}

// Tilt is kept for rigid-body runs that recorded it (a kinematic fleet stays level).
bool Tilted(const ReplaySource& s) { return s.tilt_recorded && s.metrics.dynamics == sim::Dynamics::kRigidBody; }

bool Crashed(const sim::UavSummary& u, int k) { return u.crashed_step >= 0 && k >= u.crashed_step; }

// FC of step k: B(k) covered by the UAVs live at its end, at their recorded positions;
// `uavs` is scratch of uav_count states.
double CoverageAt(const ReplaySource& s, int k, std::vector<core::UavState>& uavs) {
  const std::size_t n = uavs.size();
  for (std::size_t i = 0; i < n; ++i) {
    uavs[i].p_WB = s.trajectory[static_cast<std::size_t>(k) * n + i].p_WB;
    uavs[i].crashed = Crashed(s.metrics.per_uav[i], k);
  }
  return sim::MeasureCoverage(s.history.Boundary(k), uavs).weighted();
}

// ---------------------------------------------------------------- quantised series
// A Uint16 code per value: value = offset + scale x code for codes 0 .. 65534, one offset and
// scale per component (the data's own range), 65535 for a value that is not finite. The
// error is at most scale / 2: 1.5 cm on a 2 km axis (docs/replay.md, "Quantisation").
constexpr std::uint16_t kQuantNotFinite = 65535;
constexpr double kQuantLevels = 65534.0;

std::size_t QuantisedBytes(std::size_t values) { return Base64Bytes(2 * values); }

// The values are first rounded to Float32: a value read back from trajectory.csv through a
// unit conversion (tilt_deg -> rad -> deg) may differ from the one simulate had in its last
// bit, and the page must be the same either way (replay RUN_DIR rebuilds it byte for byte).
nlohmann::ordered_json Quantised(std::vector<double> v, int width) {
  for (double& x : v) x = static_cast<double>(static_cast<float>(x));
  const std::size_t w = static_cast<std::size_t>(width);
  std::vector<double> lo(w, std::numeric_limits<double>::infinity()), hi(w, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) continue;
    lo[i % w] = std::min(lo[i % w], v[i]);
    hi[i % w] = std::max(hi[i % w], v[i]);
  }
  std::vector<double> scale(w, 0.0);
  for (std::size_t c = 0; c < w; ++c) {
    if (!(lo[c] <= hi[c])) lo[c] = hi[c] = 0.0;  // nothing finite
    scale[c] = (hi[c] - lo[c]) / kQuantLevels;
  }
  std::vector<std::uint16_t> codes(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::size_t c = i % w;
    codes[i] = !std::isfinite(v[i]) ? kQuantNotFinite
               : scale[c] > 0.0    ? static_cast<std::uint16_t>(std::lround(std::min(kQuantLevels, (v[i] - lo[c]) / scale[c])))
                                   : 0;
  }
  nlohmann::ordered_json j;
  j["width"] = width;
  j["offset"] = lo;
  j["scale"] = scale;
  j["u16"] = Base64(codes);
  return j;
}

// The rows the series keep: every `stride`-th step (k = 0, stride, ...), all UAVs.
template <class F>
std::vector<double> SeriesRows(const ReplaySource& s, int stride, int width, F&& f) {
  const std::size_t n = static_cast<std::size_t>(s.metrics.uav_count);
  std::vector<double> out;
  out.reserve(((static_cast<std::size_t>(s.metrics.steps) + static_cast<std::size_t>(stride) - 1) / static_cast<std::size_t>(stride)) * n * static_cast<std::size_t>(width));
  for (int k = 0; k < s.metrics.steps; k += stride) {
    for (std::size_t i = 0; i < n; ++i) f(s.trajectory[static_cast<std::size_t>(k) * n + i], out);
  }
  return out;
}

void PushVec(std::vector<double>& out, const core::Vec3& v) { out.insert(out.end(), {v.x(), v.y(), v.z()}); }

// The velocity equals the setpoint on every row (a kinematic fleet): the page is told so and
// keeps one of them.
bool VelocityIsSetpoint(const ReplaySource& s) {
  return std::all_of(s.trajectory.begin(), s.trajectory.end(), [](const sim::TrajectorySample& t) { return t.v_WB == t.v_sp_W; });
}
// The shaped setpoint equals the raw one on every row (no setpoint shaping): kept once.
bool ShapedIsRaw(const ReplaySource& s) {
  return !s.shaped_recorded ||
         std::all_of(s.trajectory.begin(), s.trajectory.end(), [](const sim::TrajectorySample& t) { return t.v_shaped_W == t.v_sp_W; });
}

// The per-row series other than positions: their component counts.
int SeriesWidth(const ReplaySource& s) {
  return 3 /* sp */ + (VelocityIsSetpoint(s) ? 0 : 3) + (ShapedIsRaw(s) ? 0 : 3) + (Tilted(s) ? 1 : 0) + 2 /* power, soc */;
}

std::size_t SeriesRowsKept(const ReplaySource& s, int stride) {
  return static_cast<std::size_t>((s.metrics.steps + stride - 1) / stride) * static_cast<std::size_t>(s.metrics.uav_count);
}

// A run's base64 bytes but the fire's (grid and boundary) at series stride `stride`; the
// quantised arrays are sized per array, as the page holds them.
std::size_t RunDataBytes(const ReplaySource& s, int stride, int width) {
  const sim::RunMetrics& m = s.metrics;
  const std::size_t rows = static_cast<std::size_t>(m.steps) * static_cast<std::size_t>(m.uav_count);
  const std::size_t kept = SeriesRowsKept(s, stride);
  std::size_t bytes = Base64Bytes(12 * static_cast<std::size_t>(m.uav_count)) + QuantisedBytes(3 * rows) +
                      3 * Base64Bytes(4 * static_cast<std::size_t>(m.steps));
  // Vectors as one array of 3, scalars one each.
  const int vectors = (width - (Tilted(s) ? 1 : 0) - 2) / 3;
  bytes += static_cast<std::size_t>(vectors) * QuantisedBytes(3 * kept);
  bytes += static_cast<std::size_t>(width - 3 * vectors) * QuantisedBytes(kept);
  return bytes;
}

// The FARSITE-grade fire's cells that cannot burn (fire::UnburnableCells), as ascending cell
// indices; empty for the paper's fire, whose pages stay as they were.
std::vector<std::uint32_t> UnburnableIndices(const ReplaySource& s) {
  std::vector<std::uint32_t> out;
  if (s.scenario.fire.model != fire::FireModel::kFarsite) return out;
  const std::vector<std::uint8_t> cells = fire::UnburnableCells(s.scenario.fire, s.scenario.aoi);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (cells[c] != 0) out.push_back(static_cast<std::uint32_t>(c));
  }
  return out;
}

std::size_t GridBytes(const ReplaySource& s) {
  return 2 * Base64Bytes(4 * s.history.first_burn_step().size()) + Base64Bytes(4 * UnburnableIndices(s).size());
}

// Runs of one fire share its grid and boundary: fire f of the page is the first run with it.
bool SameFire(const ReplaySource& a, const ReplaySource& b) {
  if (&a.history == &b.history && a.metrics.steps == b.metrics.steps) return true;
  const fire::FireInfluenceMap& ma = a.history.final_map();
  const fire::FireInfluenceMap& mb = b.history.final_map();
  return a.metrics.steps == b.metrics.steps && ma.nx() == mb.nx() && ma.ny() == mb.ny() && ma.cell_m() == mb.cell_m() &&
         a.history.first_burn_step() == b.history.first_burn_step() && ma.values() == mb.values();
}

std::vector<std::size_t> FireOfRun(std::span<const ReplaySource> runs, std::vector<std::size_t>& fire_runs) {
  std::vector<std::size_t> fire_of(runs.size());
  fire_runs.clear();
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::size_t f = 0;
    while (f < fire_runs.size() && !SameFire(runs[fire_runs[f]], runs[r])) ++f;
    if (f == fire_runs.size()) fire_runs.push_back(r);
    fire_of[r] = f;
  }
  return fire_of;
}

nlohmann::ordered_json GridJson(const ReplaySource& s) {
  const fire::FireInfluenceMap& map = s.history.final_map();
  const std::vector<std::int32_t>& first = s.history.first_burn_step();
  std::vector<std::uint32_t> first_burn(first.size());
  std::vector<float> fim(first.size());
  for (std::size_t c = 0; c < first.size(); ++c) {
    // A cell first reached in step k (0-based) is burnt from K = k + 1 on; beyond the run: never.
    const bool burns = first[c] != fire::FireHistory::kNeverBurnt && first[c] < s.metrics.steps;
    first_burn[c] = burns ? static_cast<std::uint32_t>(first[c] + 1) : kPageNeverBurnt;
    fim[c] = burns ? static_cast<float>(map.values()[c]) : 0.0f;
  }
  nlohmann::ordered_json g;
  g["nx"] = map.nx();
  g["ny"] = map.ny();
  g["cell_m"] = map.cell_m();
  g["first_burn"] = Base64(first_burn);
  g["fim_final"] = Base64(fim);
  if (s.scenario.fire.model == fire::FireModel::kFarsite) {
    // Grey under the fire, and the ramp's name (as final.png).
    const std::vector<std::uint32_t> unburnable = UnburnableIndices(s);
    if (!unburnable.empty()) g["unburnable"] = Base64(unburnable);
    g["burnt_label"] = s.scenario.fire.farsite.coverage_weight == fire::CoverageWeight::kIntensity
                           ? "burnt (log fireline intensity)"
                           : "burnt";
  }
  return g;
}

// The kept frames' boundary cells (index iy * nx + ix of each point's cell): frame f whole
// when f is a multiple of kKeyframeEvery, else as the cells it lost and gained against frame
// f - 1. The boundary moves a few cells a step, so this is a few per cent of the points.
struct BoundaryCells {
  std::vector<std::uint32_t> counts;  // per frame: removed, added
  std::vector<std::uint32_t> cells;   // per frame: the removed cells, then the added ones
};

BoundaryCells EncodeBoundary(const ReplaySource& s, const std::vector<std::uint32_t>& frames) {
  const fire::FireInfluenceMap& map = s.history.final_map();
  const auto cell_of = [&](const core::BoundaryPoint& p) {
    const auto ix = static_cast<std::uint32_t>(std::floor(p.x_m / map.cell_m()));
    const auto iy = static_cast<std::uint32_t>(std::floor(p.y_m / map.cell_m()));
    return iy * static_cast<std::uint32_t>(map.nx()) + ix;
  };
  BoundaryCells out;
  std::vector<std::uint32_t> previous, current;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    current.clear();
    for (const core::BoundaryPoint& p : s.history.Boundary(static_cast<int>(frames[f]) - 1)) current.push_back(cell_of(p));
    std::sort(current.begin(), current.end());
    if (f % kKeyframeEvery == 0) {
      out.counts.push_back(0);
      out.counts.push_back(static_cast<std::uint32_t>(current.size()));
      out.cells.insert(out.cells.end(), current.begin(), current.end());
    } else {
      const std::size_t before = out.cells.size();
      std::set_difference(previous.begin(), previous.end(), current.begin(), current.end(), std::back_inserter(out.cells));
      const std::size_t removed = out.cells.size() - before;
      std::set_difference(current.begin(), current.end(), previous.begin(), previous.end(), std::back_inserter(out.cells));
      out.counts.push_back(static_cast<std::uint32_t>(removed));
      out.counts.push_back(static_cast<std::uint32_t>(out.cells.size() - before - removed));
    }
    std::swap(previous, current);
  }
  return out;
}

nlohmann::ordered_json BoundaryJson(const ReplaySource& s, int stride) {
  const std::vector<std::uint32_t> frames = FrameSteps(s.metrics.steps, stride);
  const BoundaryCells encoded = EncodeBoundary(s, frames);
  nlohmann::ordered_json b;
  b["stride"] = stride;
  b["keyframe_every"] = kKeyframeEvery;
  b["frame_steps"] = Base64(frames);
  b["counts"] = Base64(encoded.counts);
  b["cells"] = Base64(encoded.cells);
  return b;
}

nlohmann::ordered_json FireJson(const ReplaySource& s, int stride) {
  nlohmann::ordered_json f;
  f["scenario"] = core::EscapeInvalidUtf8(s.scenario.name);
  f["steps"] = s.metrics.steps;
  f["aoi"] = {{"width_m", s.scenario.aoi.size_x_m}, {"height_m", s.scenario.aoi.size_y_m}};
  f["grid"] = GridJson(s);
  f["boundary"] = BoundaryJson(s, stride);
  return f;
}

nlohmann::ordered_json UavJson(const ReplaySource& s, int stride) {
  const std::span<const sim::TrajectorySample> rows = s.trajectory;
  std::vector<float> start;
  for (const core::UavState& u : sim::DeployFleet(s.scenario)) {
    for (int a = 0; a < 3; ++a) start.push_back(static_cast<float>(u.p_WB[a]));
  }
  std::vector<double> p;
  p.reserve(3 * rows.size());
  for (const sim::TrajectorySample& t : rows) PushVec(p, t.p_WB);
  const auto vec = [&](core::Vec3 sim::TrajectorySample::*field) {
    return Quantised(SeriesRows(s, stride, 3, [&](const sim::TrajectorySample& t, std::vector<double>& o) { PushVec(o, t.*field); }), 3);
  };
  const auto scalar = [&](auto&& f) {
    return Quantised(SeriesRows(s, stride, 1, [&](const sim::TrajectorySample& t, std::vector<double>& o) { o.push_back(f(t)); }), 1);
  };
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;
  nlohmann::ordered_json u;
  u["start"] = Base64(start);
  u["p"] = Quantised(std::move(p), 3);
  u["series_stride"] = stride;
  u["v"] = VelocityIsSetpoint(s) ? nlohmann::ordered_json() : vec(&sim::TrajectorySample::v_WB);
  u["sp"] = vec(&sim::TrajectorySample::v_sp_W);
  u["shaped"] = ShapedIsRaw(s) ? nlohmann::ordered_json() : vec(&sim::TrajectorySample::v_shaped_W);
  u["tilt_deg"] = Tilted(s) ? scalar([&](const sim::TrajectorySample& t) { return t.tilt_rad * kDegPerRad; })
                            : nlohmann::ordered_json();
  u["power_w"] = scalar([](const sim::TrajectorySample& t) { return t.power_w; });
  u["soc"] = scalar([](const sim::TrajectorySample& t) { return t.soc; });
  nlohmann::ordered_json crashed = nlohmann::ordered_json::array();
  for (const sim::UavSummary& summary : s.metrics.per_uav) crashed.push_back(summary.crashed_step >= 0 ? summary.crashed_step + 1 : -1);
  u["crashed_step"] = std::move(crashed);
  return u;
}

nlohmann::ordered_json SeriesJson(const ReplaySource& s) {
  const sim::RunMetrics& m = s.metrics;
  const std::size_t n = static_cast<std::size_t>(m.uav_count);
  std::vector<float> fc, energy, ideal;
  for (const double v : ReplayCoverage(s)) fc.push_back(static_cast<float>(v));
  for (int k = 0; k < m.steps; ++k) {
    double e = 0.0, e_ideal = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const sim::TrajectorySample& t = s.trajectory[static_cast<std::size_t>(k) * n + i];
      e += t.energy_j;
      e_ideal += t.energy_idealised_j;
    }
    energy.push_back(static_cast<float>(e));
    ideal.push_back(static_cast<float>(e_ideal));
  }
  double initial = 0.0;
  for (const sim::UavSummary& u : m.per_uav) initial += u.energy_initial_j;
  const bool physical = m.energy_model == sim::EnergyModel::kPhysical;
  nlohmann::ordered_json j;
  j["fc"] = Base64(fc);
  j["energy_j"] = Base64(energy);
  j["energy_idealised_j"] = physical && s.idealised_recorded ? nlohmann::ordered_json(Base64(ideal)) : nlohmann::ordered_json();
  j["energy_initial_j"] = initial;
  return j;
}

std::string RunName(const ReplaySource& s) { return core::EscapeInvalidUtf8(s.name.empty() ? s.metrics.scenario : s.name); }

nlohmann::ordered_json RunJson(const ReplaySource& s, std::size_t fire, int series_stride) {
  const sim::RunMetrics& m = s.metrics;
  nlohmann::ordered_json j;
  j["name"] = RunName(s);
  j["scenario"] = core::EscapeInvalidUtf8(m.scenario);
  j["fire"] = fire;
  j["steps"] = m.steps;
  j["dt_s"] = m.dt_s;
  j["uav_count"] = m.uav_count;
  j["dynamics"] = sim::DynamicsName(m.dynamics);
  j["energy_model"] = sim::EnergyModelName(m.energy_model);
  j["field_mode"] = sim::FieldModeName(m.field_mode);
  j["gains"] = core::EscapeInvalidUtf8(s.gains);
  if (m.dynamics == sim::Dynamics::kRigidBody) j["airframe"] = core::EscapeInvalidUtf8(m.airframe);
  j["max_speed_mps"] = s.scenario.control.max_speed_mps;
  j["uav"] = UavJson(s, series_stride);
  j["series"] = SeriesJson(s);
  j["summary"] = {{"coverage_final", m.coverage_final}, {"coverage_mean", m.coverage_mean},
                  {"energy_remaining", m.energy_remaining}, {"collisions", m.collisions}, {"crashed", m.crashed}};
  return j;
}

nlohmann::ordered_json PageJson(std::span<const ReplaySource> runs, PageStrides strides) {
  std::vector<std::size_t> fire_runs;
  const std::vector<std::size_t> fire_of = FireOfRun(runs, fire_runs);
  std::string title;
  for (std::size_t r = 0; r < runs.size(); ++r) title.append(r ? " vs " : "").append(RunName(runs[r]));
  nlohmann::ordered_json j;
  j["format"] = 2;
  j["title"] = title;
  nlohmann::ordered_json fires = nlohmann::ordered_json::array();
  for (const std::size_t r : fire_runs) fires.push_back(FireJson(runs[r], strides.boundary));
  j["fires"] = std::move(fires);
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (std::size_t r = 0; r < runs.size(); ++r) list.push_back(RunJson(runs[r], fire_of[r], strides.series));
  j["runs"] = std::move(list);
  return j;
}

// The JSON as the text of a <script> element: '<' is written \u003c (it occurs only inside
// strings), so no "</script>" can end the element early.
std::string ScriptSafe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out.push_back(c);
    }
  }
  return out;
}

// The JSON in blocks of kDataPartBytes: the first <script id="replay-data">, each further one
// <script data-replay-part>, which the page joins in order (viewer/README.md). Chromium
// parses many 1 MiB elements faster than one of 20 MiB (0.5 s of the 2 s first-frame budget
// on this machine). The text holds no '<', so any cut is safe.
constexpr std::size_t kDataPartBytes = std::size_t{1} << 20;

std::string DataElements(const std::string& json) {
  std::string out;
  out.reserve(json.size() + 64 * (json.size() / kDataPartBytes + 1));
  for (std::size_t at = 0; at < json.size() || at == 0; at += kDataPartBytes) {
    out += at == 0 ? "<script type=\"application/json\" id=\"replay-data\">"
                   : "\n<script type=\"application/json\" data-replay-part>";
    out.append(json, at, kDataPartBytes);
    out += "</script>";
  }
  return out;
}

// viewer/`name` as built in. Inlined, a script or style must not hold text that ends its
// element or changes how the HTML parser reads it ("</script", "<script", "<!--", "</style").
std::string_view Viewer(std::string_view name) {
  const std::optional<std::string_view> text = ViewerFile(name);
  if (!text) throw std::logic_error("replay: viewer/" + std::string(name) + " was not built into the program");
  if (name != "replay.html") {
    for (const std::string_view bad : {"</script", "<script", "<!--", "</style"}) {
      if (text->find(bad) != std::string_view::npos) {
        throw std::logic_error("replay: viewer/" + std::string(name) + " contains '" + std::string(bad) +
                               "', which would break the inlined page");
      }
    }
  }
  return *text;
}

// Replaces the line holding `marker` (alone, with its indentation) by `replacement`.
void ReplaceMarkerLine(std::string& page, std::string_view marker, const std::string& replacement) {
  const std::size_t at = page.find(marker);
  if (at == std::string::npos) throw std::logic_error("replay: viewer/replay.html has no " + std::string(marker));
  const std::size_t newline = page.rfind('\n', at);
  const std::size_t begin = newline == std::string::npos ? 0 : newline + 1;
  const std::size_t end = std::min(page.find('\n', at), page.size());
  page.replace(begin, end - begin, replacement);
}

}  // namespace

std::vector<double> ReplayCoverage(const ReplaySource& s) {
  CheckSource(s);
  std::vector<core::UavState> uavs(static_cast<std::size_t>(s.metrics.uav_count));
  std::vector<double> fc(static_cast<std::size_t>(s.metrics.steps));
  for (int k = 0; k < s.metrics.steps; ++k) fc[static_cast<std::size_t>(k)] = CoverageAt(s, k, uavs);
  return fc;
}

double ReplayFinalCoverage(const ReplaySource& s) {
  CheckSource(s);
  std::vector<core::UavState> uavs(static_cast<std::size_t>(s.metrics.uav_count));
  return CoverageAt(s, s.metrics.steps - 1, uavs);
}

std::size_t ReplayBoundaryBytes(const ReplaySource& s, int stride) {
  const std::vector<std::uint32_t> frames = FrameSteps(s.metrics.steps, stride);
  const BoundaryCells encoded = EncodeBoundary(s, frames);
  return Base64Bytes(4 * frames.size()) + Base64Bytes(4 * encoded.counts.size()) + Base64Bytes(4 * encoded.cells.size());
}

std::size_t ReplayDataBytes(std::span<const ReplaySource> runs, PageStrides strides) {
  std::vector<std::size_t> fire_runs;
  FireOfRun(runs, fire_runs);
  std::size_t bytes = 0;
  for (const std::size_t r : fire_runs) bytes += GridBytes(runs[r]) + ReplayBoundaryBytes(runs[r], strides.boundary);
  for (const ReplaySource& s : runs) bytes += RunDataBytes(s, strides.series, SeriesWidth(s));
  return bytes;
}

std::size_t ReplayDataBytes(const ReplaySource& s, int stride) {
  return ReplayDataBytes(std::span<const ReplaySource>(&s, 1), PageStrides{stride, 1});
}

PageStrides AutomaticStrides(std::span<const ReplaySource> runs, int boundary_stride) {
  if (runs.empty()) throw std::invalid_argument("replay: a page needs at least one run");
  for (const ReplaySource& s : runs) CheckSource(s);
  std::vector<std::size_t> fire_runs;
  FireOfRun(runs, fire_runs);
  int longest = 1;
  std::size_t fixed = 0;  // the grids and every run at series stride 1
  std::vector<int> widths;
  for (const ReplaySource& s : runs) {
    longest = std::max(longest, s.metrics.steps);
    widths.push_back(SeriesWidth(s));
    fixed += RunDataBytes(s, 1, widths.back());
  }
  // The grids once: a FARSITE-grade fire's counts its cells that cannot burn (UnburnableCells).
  std::size_t grids = 0;
  for (const std::size_t r : fire_runs) grids += GridBytes(runs[r]);
  fixed += grids;
  const auto boundary_bytes = [&](int stride) {
    std::size_t b = 0;
    for (const std::size_t r : fire_runs) b += ReplayBoundaryBytes(runs[r], stride);  // encodes: once per stride
    return b;
  };
  PageStrides strides{boundary_stride > 0 ? boundary_stride : 1, 1};
  std::size_t boundary = boundary_bytes(strides.boundary);
  if (boundary_stride <= 0) {
    while (strides.boundary < longest && fixed + boundary > kReplayDataBudgetBytes && boundary > kReplayBoundaryFloorBytes) {
      boundary = boundary_bytes(++strides.boundary);
    }
  }
  const auto total = [&](int series) {
    std::size_t b = boundary + grids;
    for (std::size_t r = 0; r < runs.size(); ++r) b += RunDataBytes(runs[r], series, widths[r]);
    return b;
  };
  const int most = std::min(longest, kReplayMaxSeriesStride);
  while (strides.series < most && total(strides.series) > kReplayFastDataBytes) ++strides.series;
  return strides;
}

int AutomaticReplayStride(const ReplaySource& s) { return AutomaticStrides(std::span<const ReplaySource>(&s, 1)).boundary; }

PageStrides ReplayPageStrides(std::span<const ReplaySource> runs, int boundary_stride) {
  if (boundary_stride < 0) throw std::invalid_argument("replay: the boundary stride must be >= 0 (0: automatic)");
  return AutomaticStrides(runs, boundary_stride);
}

std::span<const std::string_view> ReplayScriptParts() { return kScriptParts; }

std::string ReplayHtml(std::span<const ReplaySource> runs, int boundary_stride) {
  return ReplayHtml(runs, ReplayPageStrides(runs, boundary_stride));
}

std::string ReplayHtml(std::span<const ReplaySource> runs, PageStrides strides) {
  if (runs.empty()) throw std::invalid_argument("replay: a page needs at least one run");
  if (strides.boundary < 1 || strides.series < 1) throw std::invalid_argument("replay: strides must be >= 1");
  for (const ReplaySource& s : runs) CheckSource(s);
  std::string page(Viewer("replay.html"));
  ReplaceMarkerLine(page, "<!--@FIRETRACK_STYLE@-->", "<style>\n" + std::string(Viewer("replay.css")) + "</style>");
  ReplaceMarkerLine(page, "<!--@FIRETRACK_DATA@-->", DataElements(ScriptSafe(PageJson(runs, strides).dump())));
  std::string script = "<script>\n(function () {\n'use strict';\n";
  for (const std::string_view part : kScriptParts) script += Viewer(part);
  ReplaceMarkerLine(page, "<!--@FIRETRACK_SCRIPT@-->", script + "})();\n</script>");
  return page;
}

std::string ReplayHtml(const ReplaySource& source, int boundary_stride) {
  return ReplayHtml(std::span<const ReplaySource>(&source, 1), boundary_stride);
}

void WriteReplay(const std::filesystem::path& path, std::span<const ReplaySource> runs, int boundary_stride) {
  output::WriteFileAtomic(path, ReplayHtml(runs, boundary_stride));
}

void WriteReplay(const std::filesystem::path& path, std::span<const ReplaySource> runs, PageStrides strides) {
  output::WriteFileAtomic(path, ReplayHtml(runs, strides));
}

void WriteReplay(const std::filesystem::path& path, const ReplaySource& source, int boundary_stride) {
  WriteReplay(path, std::span<const ReplaySource>(&source, 1), boundary_stride);
}

std::vector<std::string> DistinctRunNames(std::span<const std::filesystem::path> dirs) {
  std::vector<std::vector<std::string>> parts;
  std::size_t deepest = 1;
  for (const std::filesystem::path& d : dirs) {
    std::vector<std::string> p;
    for (const std::filesystem::path& c : d.lexically_normal()) {
      if (!c.empty() && c != "/" && c != ".") p.push_back(c.string());
    }
    if (p.empty()) p.push_back(d.string());
    deepest = std::max(deepest, p.size());
    parts.push_back(std::move(p));
  }
  const auto tail = [](const std::vector<std::string>& p, std::size_t count) {
    std::string name;
    for (std::size_t i = p.size() - std::min(count, p.size()); i < p.size(); ++i) name.append(name.empty() ? "" : "/").append(p[i]);
    return name;
  };
  for (std::size_t count = 1;; ++count) {
    std::vector<std::string> names;
    for (const std::vector<std::string>& p : parts) names.push_back(tail(p, count));
    std::vector<std::string> sorted = names;
    std::sort(sorted.begin(), sorted.end());
    if (count >= deepest || std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) return names;
  }
}

}  // namespace firetrack::replay
