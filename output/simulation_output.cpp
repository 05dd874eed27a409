#include "output/simulation_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/text.hpp"
#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"

namespace firetrack::output {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace


const std::array<std::string_view, kTrajectoryColumns>& TrajectoryColumnNames() {
  static constexpr std::array<std::string_view, kTrajectoryColumns> kNames = {
      "step", "t_s", "uav", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps", "energy_j",
      "vx_sp_mps", "vy_sp_mps", "vz_sp_mps", "power_w", "soc", "voltage_v", "tilt_deg",
      "energy_idealised_j", "wind_x_mps", "wind_y_mps", "wind_z_mps", "vx_shaped_mps", "vy_shaped_mps",
      "vz_shaped_mps"};
  return kNames;
}

std::array<double, kTrajectoryColumns> TrajectoryRow(const sim::TrajectorySample& t, double dt_s) {
  return {static_cast<double>(t.step), (t.step + 1) * dt_s, static_cast<double>(t.uav),
          t.p_WB.x(), t.p_WB.y(), t.p_WB.z(), t.v_WB.x(), t.v_WB.y(), t.v_WB.z(), t.energy_j,
          t.v_sp_W.x(), t.v_sp_W.y(), t.v_sp_W.z(), t.power_w, t.soc, t.voltage_v, t.tilt_rad * kDegPerRad,
          t.energy_idealised_j, t.wind_W.x(), t.wind_W.y(), t.wind_W.z(),
          t.v_shaped_W.x(), t.v_shaped_W.y(), t.v_shaped_W.z()};
}

void WriteTrajectoryCsv(const std::filesystem::path& path, const sim::RunResult& result, double dt_s) {
  const auto& names = TrajectoryColumnNames();
  CsvWriter csv(std::vector<std::string>(names.begin(), names.end()));
  csv.Reserve(result.trajectory.size());
  for (const sim::TrajectorySample& t : result.trajectory) {
    const std::array<double, kTrajectoryColumns> row = TrajectoryRow(t, dt_s);
    csv.Add(t.step).Add(row[1]).Add(t.uav);  // the step and the UAV as whole numbers
    for (std::size_t c = 3; c < kTrajectoryColumns; ++c) csv.Add(row[c]);
    csv.EndRow();
  }
  csv.Save(path);
}

}  // namespace firetrack::output
