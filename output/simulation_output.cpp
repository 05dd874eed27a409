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


void WriteTrajectoryCsv(const std::filesystem::path& path, const sim::RunResult& result, double dt_s) {
  CsvWriter csv({"step", "t_s", "uav", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps", "energy_j",
                 "vx_sp_mps", "vy_sp_mps", "vz_sp_mps", "power_w", "soc", "voltage_v", "tilt_deg",
                 "energy_idealised_j", "wind_x_mps", "wind_y_mps", "wind_z_mps"});
  csv.Reserve(result.trajectory.size());
  for (const sim::TrajectorySample& t : result.trajectory) {
    csv.Add(t.step).Add((t.step + 1) * dt_s).Add(t.uav);
    csv.Add(t.p_WB.x()).Add(t.p_WB.y()).Add(t.p_WB.z());
    csv.Add(t.v_WB.x()).Add(t.v_WB.y()).Add(t.v_WB.z()).Add(t.energy_j);
    csv.Add(t.v_sp_W.x()).Add(t.v_sp_W.y()).Add(t.v_sp_W.z());
    csv.Add(t.power_w).Add(t.soc).Add(t.voltage_v).Add(t.tilt_rad * kDegPerRad).Add(t.energy_idealised_j);
    csv.Add(t.wind_W.x()).Add(t.wind_W.y()).Add(t.wind_W.z()).EndRow();
  }
  csv.Save(path);
}

}  // namespace firetrack::output
