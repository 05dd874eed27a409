#pragma once
// replay.html (docs/design.md section 18): one self-contained page that animates one finished
// run, or several side by side under one time cursor (a comparison). The page's code is
// viewer/ (embedded at build time, replay/viewer_assets.hpp); the runs' data go into it as one
// JSON document of base64 typed arrays (format 2, docs/replay.md has the layout).

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fire/fire_history.hpp"
#include "sim/metrics.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"

namespace firetrack::replay {

/// The size the automatic strides keep a page's data under [bytes]: 24 MiB, one below the
/// 25 MiB of docs/design.md section 18, left for the page's code and the JSON around the arrays.
inline constexpr std::size_t kReplayDataBudgetBytes = std::size_t{24} << 20;

/// What a replay is made from. `metrics` needs scenario, uav_count, steps, dt_s, dynamics,
/// energy_model, field_mode, airframe, the summary numbers and per_uav (energy_initial_j,
/// crashed_step); `trajectory` holds steps x uav_count rows, step-major, as sim::RunJob
/// records them.
struct ReplaySource {
  const sim::Scenario& scenario;  // the run's, with its uav_count and steps
  const fire::FireHistory& history;
  const sim::RunMetrics& metrics;
  std::span<const sim::TrajectorySample> trajectory;
  bool tilt_recorded = true;      // false: tilt_rad holds nothing (a trajectory.csv without it)
  bool idealised_recorded = true; // false: energy_idealised_j holds nothing
  bool shaped_recorded = true;    // false: v_shaped_W holds nothing (shown as the raw setpoint)
  std::string name{};             // the run's short name in a comparison (empty: the scenario's)
  std::string gains{};            // the gains' name or file (empty: not known)
};

/// The size the UAV series' automatic stride keeps a page's data under [bytes]: a 17 MiB page
/// shows its first frame in about 1.2 s on the 2-core VM, most of it the browser's parsing
/// (docs/replay.md, "The strides and the size rule"), so a bigger one would eat the 2 s
/// budget's margin; a fleet past it keeps its velocity, setpoints, tilt, power and SoC every
/// few steps (positions stay every step).
inline constexpr std::size_t kReplayFastDataBytes = std::size_t{17} << 20;

/// The largest series stride the size rule picks: past it the charts would lose what they show.
inline constexpr int kReplayMaxSeriesStride = 10;

/// The boundary's share that the automatic stride never goes below [bytes]: a fleet whose
/// UAV series alone fill the budget still gets its boundary every few steps.
inline constexpr std::size_t kReplayBoundaryFloorBytes = std::size_t{6} << 20;

/// How often the page keeps what it keeps. boundary: B(k) every `boundary` steps and at the
/// last step; series: the UAVs' velocity, setpoints, tilt, power and SoC every `series`
/// steps (positions, FC and the fleet's energy are kept every step).
struct PageStrides {
  int boundary = 1;
  int series = 1;
};

/// Size of a page's data at `strides` [bytes]: every base64 array, without the page's code
/// and the JSON keys (runs of one fire share its arrays); and of one run's boundary alone.
std::size_t ReplayDataBytes(std::span<const ReplaySource> runs, PageStrides strides);
std::size_t ReplayDataBytes(const ReplaySource& source, int boundary_stride);
std::size_t ReplayBoundaryBytes(const ReplaySource& source, int boundary_stride);

/// The smallest boundary stride whose data fit kReplayDataBudgetBytes, or whose boundaries
/// fit kReplayBoundaryFloorBytes; then the smallest series stride whose data fit
/// kReplayFastDataBytes, at most kReplayMaxSeriesStride.
/// `boundary_stride` > 0 fixes the boundary's.
PageStrides AutomaticStrides(std::span<const ReplaySource> runs, int boundary_stride = 0);
int AutomaticReplayStride(const ReplaySource& source);  // AutomaticStrides(source).boundary

/// viewer/'s script files in the order the page inlines them.
std::span<const std::string_view> ReplayScriptParts();

/// The page of one run or of several (a comparison: one time cursor, their maps side by side,
/// their charts overlaid). `boundary_stride` 0: automatic. Throws std::invalid_argument when a
/// trajectory does not match its metrics (row count, order), for no run, or a stride < 0.
std::string ReplayHtml(std::span<const ReplaySource> runs, int boundary_stride = 0);
std::string ReplayHtml(const ReplaySource& source, int boundary_stride = 0);

/// The strides ReplayHtml(runs, boundary_stride) uses.
PageStrides ReplayPageStrides(std::span<const ReplaySource> runs, int boundary_stride = 0);

/// The page at strides already chosen (ReplayPageStrides), so a caller that reports them does
/// not pick them twice. Throws std::invalid_argument as above, or for a stride < 1.
std::string ReplayHtml(std::span<const ReplaySource> runs, PageStrides strides);
void WriteReplay(const std::filesystem::path& path, std::span<const ReplaySource> runs, PageStrides strides);

/// FC of every step recomputed from the trajectory: the coverage of B(k) by the UAVs live at
/// the end of step k, at their recorded positions (sim::MeasureCoverage).
std::vector<double> ReplayCoverage(const ReplaySource& source);

/// The last step's FC alone, as ReplayCoverage(source).back() (replay RUN_DIR's check that
/// the scenario is the run's).
double ReplayFinalCoverage(const ReplaySource& source);

/// Writes ReplayHtml atomically to `path`.
void WriteReplay(const std::filesystem::path& path, const ReplaySource& source, int boundary_stride = 0);
void WriteReplay(const std::filesystem::path& path, std::span<const ReplaySource> runs, int boundary_stride = 0);

/// The shortest distinct names for runs read from `dirs`: each directory's last path
/// components, as few as make the names differ (a/run, b/run -> "a/run", "b/run").
std::vector<std::string> DistinctRunNames(std::span<const std::filesystem::path> dirs);

}  // namespace firetrack::replay
