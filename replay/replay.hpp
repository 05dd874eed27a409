#pragma once
// replay.html (docs/design.md section 18): one self-contained page that animates a finished run. The
// page's code is viewer/ (embedded at build time, replay/viewer_assets.hpp); the run's data goes
// into it as one JSON document of base64 typed arrays (docs/replay.md has the layout).

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "fire/fire_history.hpp"
#include "sim/metrics.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"

namespace firetrack::replay {

/// The file size the automatic stride keeps a replay under [bytes]: 24 MiB, one below the
/// 25 MiB of docs/design.md section 18, left for the page's code and the JSON around the arrays.
inline constexpr std::size_t kReplayDataBudgetBytes = std::size_t{24} << 20;

/// What a replay is made from. `metrics` needs scenario, uav_count, steps, dt_s, dynamics,
/// energy_model, airframe, the summary numbers and per_uav (energy_initial_j, crashed_step);
/// `trajectory` holds steps x uav_count rows, step-major, as sim::RunJob records them.
struct ReplaySource {
  const sim::Scenario& scenario;  // the run's, with its uav_count and steps
  const fire::FireHistory& history;
  const sim::RunMetrics& metrics;
  std::span<const sim::TrajectorySample> trajectory;
  bool tilt_recorded = true;      // false: tilt_rad holds nothing (a trajectory.csv without it)
  bool idealised_recorded = true; // false: energy_idealised_j holds nothing
};

/// The boundary's share that the automatic stride never goes below [bytes]: a fleet whose
/// UAV series alone fill the budget (120 UAVs x 6000 steps) still gets its boundary every
/// few steps, and its file is then larger than 25 MiB (docs/replay.md).
inline constexpr std::size_t kReplayBoundaryFloorBytes = std::size_t{6} << 20;

/// Size of the page's data at boundary stride `stride` [bytes]: every base64 array, without
/// the page's code and the JSON keys; and of the boundary's arrays alone.
std::size_t ReplayDataBytes(const ReplaySource& source, int stride);
std::size_t ReplayBoundaryBytes(const ReplaySource& source, int stride);

/// The smallest stride (boundary points kept every `stride` steps, and at the last step)
/// whose data fit kReplayDataBudgetBytes, or whose boundary fits kReplayBoundaryFloorBytes.
int AutomaticReplayStride(const ReplaySource& source);

/// viewer/'s script files in the order the page inlines them.
std::span<const std::string_view> ReplayScriptParts();

/// The page. `stride` 0: AutomaticReplayStride. Throws std::invalid_argument when the
/// trajectory does not match the metrics (row count, order) or stride < 0.
std::string ReplayHtml(const ReplaySource& source, int stride = 0);

/// FC of every step recomputed from the trajectory: the coverage of B(k) by the UAVs live at
/// the end of step k, at their recorded positions (sim::MeasureCoverage).
std::vector<double> ReplayCoverage(const ReplaySource& source);

/// The last step's FC alone, as ReplayCoverage(source).back() (replay RUN_DIR's check that
/// the scenario is the run's).
double ReplayFinalCoverage(const ReplaySource& source);

/// Writes ReplayHtml atomically to `path`.
void WriteReplay(const std::filesystem::path& path, const ReplaySource& source, int stride = 0);

}  // namespace firetrack::replay
