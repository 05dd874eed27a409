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
#include "output/atomic_file.hpp"
#include "replay/viewer_assets.hpp"

namespace firetrack::replay {

namespace {

static_assert(std::endian::native == std::endian::little, "the page reads little-endian typed arrays");

constexpr std::uint32_t kPageNeverBurnt = std::numeric_limits<std::uint32_t>::max();  // grid.first_burn
constexpr std::size_t kKeyframeEvery = 64;  // boundary frames kept whole; the others as changes
// The page's script, in the order it is inlined into one function (viewer/README.md).
constexpr std::array<std::string_view, 4> kScriptParts = {"data.js", "map.js", "charts.js", "page.js"};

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

// Every array's base64 bytes but the boundary's.
std::size_t FixedDataBytes(const ReplaySource& s) {
  const sim::RunMetrics& m = s.metrics;
  const std::size_t cells = s.history.first_burn_step().size();
  const std::size_t rows = static_cast<std::size_t>(m.steps) * static_cast<std::size_t>(m.uav_count);
  const std::size_t steps = static_cast<std::size_t>(m.steps);
  const std::size_t per_row_floats = 3 + 2 + (Tilted(s) ? 1 : 0) + 2;  // p, speeds, tilt, power, soc
  return 2 * Base64Bytes(4 * cells)                                    // first burn, final value
         + Base64Bytes(12 * static_cast<std::size_t>(m.uav_count)) + per_row_floats * Base64Bytes(4 * rows) +
         3 * Base64Bytes(4 * steps);
}

// One Float32 value per trajectory row.
template <class F>
std::vector<float> PerRow(std::span<const sim::TrajectorySample> rows, F&& f) {
  std::vector<float> out(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) out[r] = static_cast<float>(f(rows[r]));
  return out;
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

nlohmann::ordered_json UavJson(const ReplaySource& s) {
  const std::span<const sim::TrajectorySample> rows = s.trajectory;
  std::vector<float> start, p(3 * rows.size());
  for (const core::UavState& u : sim::DeployFleet(s.scenario)) {
    for (int a = 0; a < 3; ++a) start.push_back(static_cast<float>(u.p_WB[a]));
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (int a = 0; a < 3; ++a) p[3 * r + a] = static_cast<float>(rows[r].p_WB[a]);
  }
  constexpr double kDegPerRad = 180.0 / std::numbers::pi;
  nlohmann::ordered_json u;
  u["start"] = Base64(start);
  u["p"] = Base64(p);
  u["speed_mps"] = Base64(PerRow(rows, [](const sim::TrajectorySample& t) { return t.v_WB.norm(); }));
  u["speed_sp_mps"] = Base64(PerRow(rows, [](const sim::TrajectorySample& t) { return t.v_sp_W.norm(); }));
  u["tilt_deg"] = Tilted(s)
                      ? nlohmann::ordered_json(Base64(PerRow(rows, [&](const sim::TrajectorySample& t) { return t.tilt_rad * kDegPerRad; })))
                      : nlohmann::ordered_json();
  u["power_w"] = Base64(PerRow(rows, [](const sim::TrajectorySample& t) { return t.power_w; }));
  u["soc"] = Base64(PerRow(rows, [](const sim::TrajectorySample& t) { return t.soc; }));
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

nlohmann::ordered_json ReplayJson(const ReplaySource& s, int stride) {
  const sim::RunMetrics& m = s.metrics;
  nlohmann::ordered_json j;
  j["format"] = 1;
  j["title"] = core::EscapeInvalidUtf8(m.scenario);
  j["scenario"] = core::EscapeInvalidUtf8(m.scenario);
  j["steps"] = m.steps;
  j["dt_s"] = m.dt_s;
  j["uav_count"] = m.uav_count;
  j["dynamics"] = sim::DynamicsName(m.dynamics);
  j["energy_model"] = sim::EnergyModelName(m.energy_model);
  if (m.dynamics == sim::Dynamics::kRigidBody) j["airframe"] = core::EscapeInvalidUtf8(m.airframe);
  j["aoi"] = {{"width_m", s.scenario.aoi.size_x_m}, {"height_m", s.scenario.aoi.size_y_m}};
  j["grid"] = GridJson(s);
  j["boundary"] = BoundaryJson(s, stride);
  j["uav"] = UavJson(s);
  j["series"] = SeriesJson(s);
  j["summary"] = {{"coverage_final", m.coverage_final}, {"coverage_mean", m.coverage_mean},
                  {"energy_remaining", m.energy_remaining}, {"collisions", m.collisions}, {"crashed", m.crashed}};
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

std::size_t ReplayDataBytes(const ReplaySource& s, int stride) { return FixedDataBytes(s) + ReplayBoundaryBytes(s, stride); }

int AutomaticReplayStride(const ReplaySource& s) {
  const std::size_t fixed = FixedDataBytes(s);
  for (int stride = 1; stride < s.metrics.steps; ++stride) {
    const std::size_t boundary = ReplayBoundaryBytes(s, stride);  // encodes the boundary: once per stride
    if (fixed + boundary <= kReplayDataBudgetBytes || boundary <= kReplayBoundaryFloorBytes) return stride;
  }
  return std::max(1, s.metrics.steps);
}

std::span<const std::string_view> ReplayScriptParts() { return kScriptParts; }

std::string ReplayHtml(const ReplaySource& source, int stride) {
  CheckSource(source);
  if (stride < 0) throw std::invalid_argument("replay: the boundary stride must be >= 0 (0: automatic)");
  if (stride == 0) stride = AutomaticReplayStride(source);
  std::string page(Viewer("replay.html"));
  ReplaceMarkerLine(page, "<!--@FIRETRACK_STYLE@-->", "<style>\n" + std::string(Viewer("replay.css")) + "</style>");
  ReplaceMarkerLine(page, "<!--@FIRETRACK_DATA@-->", DataElements(ScriptSafe(ReplayJson(source, stride).dump())));
  std::string script = "<script>\n(function () {\n'use strict';\n";
  for (const std::string_view part : kScriptParts) script += Viewer(part);
  ReplaceMarkerLine(page, "<!--@FIRETRACK_SCRIPT@-->", script + "})();\n</script>");
  return page;
}

void WriteReplay(const std::filesystem::path& path, const ReplaySource& source, int stride) {
  output::WriteFileAtomic(path, ReplayHtml(source, stride));
}

}  // namespace firetrack::replay
