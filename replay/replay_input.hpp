#pragma once
// Reading a finished run back from its directory for `firetrack replay RUN_DIR`: the
// metrics.json and trajectory.csv that `simulate` writes (docs/design.md section 14), from this
// version or an older one (docs/replay.md says which columns are needed).

#include <filesystem>
#include <string>
#include <vector>

#include "sim/metrics.hpp"
#include "sim/simulation.hpp"

namespace firetrack::replay {

/// trajectory.csv is large (about 250 bytes per UAV-step row: 23 MB for 15 UAVs x 6000
/// steps); it is read up to this size.
inline constexpr std::size_t kMaxTrajectoryBytes = std::size_t{4} << 30;

struct RecordedRun {
  sim::RunMetrics metrics;  // what metrics.json holds of it (summary, per_uav crash steps, energy)
  std::vector<sim::TrajectorySample> trajectory;  // steps x uav_count rows, step-major
  bool tilt_recorded = false;       // the file has tilt_deg (firetrack after issue 14)
  bool idealised_recorded = false;  // ... and energy_idealised_j
  std::string fire_digest;  // metrics.json's fire_digest (fire::FireDigest of the run's fire); empty: an older run
  std::string gains_file;   // metrics.json's gains_file (the --gains argument); empty if absent
  bool shaped_recorded = false;     // ... and vx_shaped_mps, vy_shaped_mps, vz_shaped_mps (without them
                                    // each sample's v_shaped_W is its v_sp_W)
};

/// Reads DIR/metrics.json and DIR/trajectory.csv. Throws core::InputError naming the file,
/// line and key for a missing file, malformed JSON or CSV, a missing key or column, a value
/// out of range, or rows that do not make steps x uav_count step-major rows. metrics.json's
/// fire_digest and gains_file and trajectory.csv's shaped-setpoint columns are optional (a
/// run directory of an older version lacks them); where present, they are checked too.
RecordedRun ReadRecordedRun(const std::filesystem::path& dir);

/// The same from the two files' texts; the names label the messages (the fuzz target's
/// entry, tests/fuzz/run_fuzz.cpp).
RecordedRun ParseRecordedRun(const std::string& metrics_text, const std::string& metrics_file,
                             std::string trajectory_text, const std::string& trajectory_file);

}  // namespace firetrack::replay
