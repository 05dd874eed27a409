// A file that gives nothing but what is required reads back exactly the default-constructed
// structs, bit for bit and field by field: the tables write no default of their own.

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "config/config_reader.hpp"

namespace firetrack::config {
namespace {

bool Same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool Same(int a, int b) { return a == b; }
bool Same(bool a, bool b) { return a == b; }
bool Same(std::uint32_t a, std::uint32_t b) { return a == b; }
bool Same(std::uint64_t a, std::uint64_t b) { return a == b; }
bool Same(const std::string& a, const std::string& b) { return a == b; }
bool Same(control::BoundaryTarget a, control::BoundaryTarget b) { return a == b; }
bool Same(control::SetpointShaping a, control::SetpointShaping b) { return a == b; }
bool Same(const core::Vec2& a, const core::Vec2& b) { return Same(a.x(), b.x()) && Same(a.y(), b.y()); }
bool Same(const core::Vec3& a, const core::Vec3& b) {
  return Same(a.x(), b.x()) && Same(a.y(), b.y()) && Same(a.z(), b.z());
}
bool Same(const std::vector<std::string>& a, const std::vector<std::string>& b) { return a == b; }
bool Same(const std::vector<fire::HeatSourceSpec>& a, const std::vector<fire::HeatSourceSpec>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!Same(a[i].x_m, b[i].x_m) || !Same(a[i].y_m, b[i].y_m) || !Same(a[i].intensity_kw_per_m, b[i].intensity_kw_per_m)) {
      return false;
    }
  }
  return true;
}
bool Same(const std::vector<energy::OcvPoint>& a, const std::vector<energy::OcvPoint>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!Same(a[i].soc, b[i].soc) || !Same(a[i].cell_v, b[i].cell_v)) return false;
  }
  return true;
}

#define EXPECT_SAME(read, fresh, field) EXPECT_TRUE(Same((read).field, (fresh).field)) << #field

TEST(ParamDefaultsTest, AScenarioFileWithOnlyItsNameIsTheDefaultScenario) {
  const sim::Scenario r = ParseScenario("name: default\n", "s.yaml");
  const sim::Scenario d;
  EXPECT_SAME(r, d, name);
  EXPECT_EQ(r.source, "s.yaml");
  EXPECT_SAME(r, d, steps);
  EXPECT_SAME(r, d, dt_s);
  EXPECT_SAME(r, d, aoi.size_x_m);
  EXPECT_SAME(r, d, aoi.size_y_m);
  EXPECT_SAME(r, d, fire.wind_direction_rad);
  EXPECT_SAME(r, d, fire.wind_speed_mps);
  EXPECT_SAME(r, d, fire.spread_rate_m_per_min);
  EXPECT_SAME(r, d, fire.source_count);
  EXPECT_SAME(r, d, fire.ignition_center_m);
  EXPECT_SAME(r, d, fire.ignition_spread_m);
  EXPECT_SAME(r, d, fire.intensity_mean_kw_per_m);
  EXPECT_SAME(r, d, fire.intensity_sd_kw_per_m);
  EXPECT_SAME(r, d, fire.intensity_min_kw_per_m);
  EXPECT_SAME(r, d, fire.intensity_max_kw_per_m);
  EXPECT_SAME(r, d, fire.cell_m);
  EXPECT_SAME(r, d, fire.seed);
  EXPECT_SAME(r, d, fire.sources);
  EXPECT_SAME(r, d, fleet.uav_count);
  EXPECT_SAME(r, d, fleet.start_altitude_m);
  EXPECT_SAME(r, d, fleet.launch_center_m);
  EXPECT_SAME(r, d, fleet.launch_at_ignition);
  EXPECT_SAME(r, d, fleet.collision_distance_m);
  EXPECT_SAME(r, d, control.boundary_points);
  EXPECT_SAME(r, d, control.boundary_target);
  EXPECT_SAME(r, d, control.neighbour_range_m);
  EXPECT_SAME(r, d, control.max_speed_mps);
  EXPECT_SAME(r, d, control.max_climb_rate_mps);
  EXPECT_SAME(r, d, control.min_altitude_m);
  EXPECT_SAME(r, d, control.max_altitude_m);
  EXPECT_SAME(r, d, control.min_distance_m);
  EXPECT_SAME(r, d, control.min_intensity);
  EXPECT_SAME(r, d, energy.initial_energy_j);
  EXPECT_SAME(r, d, energy.hover_energy_j);
  EXPECT_SAME(r, d, energy.altitude_energy_j);
  EXPECT_SAME(r, d, energy.linear_energy_j);
  EXPECT_SAME(r, d, energy.motion_threshold_m);
  EXPECT_SAME(r, d, rigid_body.airframe);
  EXPECT_SAME(r, d, rigid_body.physics_hz);
  EXPECT_SAME(r, d, rigid_body.wind_on_uav_scale);
  EXPECT_SAME(r, d, rigid_body.power_sample_hz);
}

TEST(ParamDefaultsTest, AnAirframeFileWithOnlyItsNameIsTheDefaultAirframe) {
  const sim::Airframe r = ParseAirframe("name: paper-quad\n", "a.yaml");
  const sim::Airframe d;
  EXPECT_SAME(r, d, name);
  EXPECT_EQ(r.source, "a.yaml");
  EXPECT_SAME(r, d, physics.mass_kg);
  EXPECT_SAME(r, d, physics.dry_mass_kg);
  EXPECT_SAME(r, d, physics.inertia_kg_m2);
  EXPECT_SAME(r, d, physics.arm_length_m);
  EXPECT_SAME(r, d, physics.rotor_radius_m);
  EXPECT_SAME(r, d, physics.thrust_coefficient);
  EXPECT_SAME(r, d, physics.torque_coefficient);
  EXPECT_SAME(r, d, physics.motor_time_constant_s);
  EXPECT_SAME(r, d, physics.rotor_speed_min_rad_s);
  EXPECT_SAME(r, d, physics.rotor_speed_max_rad_s);
  EXPECT_SAME(r, d, physics.drag_area_side_m2);
  EXPECT_SAME(r, d, physics.drag_area_top_m2);
  EXPECT_SAME(r, d, physics.collision_radius_m);
  EXPECT_SAME(r, d, physics.air_density_kg_m3);
  EXPECT_SAME(r, d, controller.velocity_xy_p);
  EXPECT_SAME(r, d, controller.velocity_xy_i);
  EXPECT_SAME(r, d, controller.velocity_xy_d);
  EXPECT_SAME(r, d, controller.velocity_z_p);
  EXPECT_SAME(r, d, controller.velocity_z_i);
  EXPECT_SAME(r, d, controller.velocity_z_d);
  EXPECT_SAME(r, d, controller.velocity_integrator_max_mps2);
  EXPECT_SAME(r, d, controller.anti_windup_scale);
  EXPECT_SAME(r, d, controller.velocity_integrator_hold);
  EXPECT_SAME(r, d, controller.max_tilt_rad);
  EXPECT_SAME(r, d, controller.thrust_min_fraction);
  EXPECT_SAME(r, d, controller.thrust_max_fraction);
  EXPECT_SAME(r, d, controller.max_descent_rate_mps);
  EXPECT_SAME(r, d, controller.max_ascent_rate_mps);
  EXPECT_SAME(r, d, controller.attitude_roll_pitch_p);
  EXPECT_SAME(r, d, controller.attitude_yaw_p);
  EXPECT_SAME(r, d, controller.rate_roll_pitch_max_rad_s);
  EXPECT_SAME(r, d, controller.rate_yaw_max_rad_s);
  EXPECT_SAME(r, d, controller.rate_p);
  EXPECT_SAME(r, d, controller.rate_i);
  EXPECT_SAME(r, d, controller.rate_d);
  EXPECT_SAME(r, d, controller.rate_integrator_max_rad_s2);
  EXPECT_SAME(r, d, controller.velocity_loop_hz);
  EXPECT_SAME(r, d, controller.attitude_loop_hz);
  EXPECT_SAME(r, d, controller.setpoint_shaping);
  EXPECT_SAME(r, d, controller.max_accel_hor_mps2);
  EXPECT_SAME(r, d, controller.max_jerk_mps3);
  EXPECT_SAME(r, d, controller.max_accel_up_mps2);
  EXPECT_SAME(r, d, controller.max_accel_down_mps2);
  EXPECT_SAME(r, d, power.induced_power_factor);
  EXPECT_SAME(r, d, power.profile_drag_coefficient);
  EXPECT_SAME(r, d, power.solidity);
  EXPECT_SAME(r, d, power.electrical_efficiency);
  EXPECT_SAME(r, d, power.avionics_power_w);
  EXPECT_SAME(r, d, battery.series_cells);
  EXPECT_SAME(r, d, battery.capacity_ah);
  EXPECT_SAME(r, d, battery.r0_ohm);
  EXPECT_SAME(r, d, battery.r1_ohm);
  EXPECT_SAME(r, d, battery.c1_f);
  EXPECT_SAME(r, d, battery.ocv_curve);
  EXPECT_SAME(r, d, battery.soc_floor);
  EXPECT_SAME(r, d, battery.cutoff_cell_v);
  EXPECT_SAME(r, d, battery.initial_soc);
  EXPECT_SAME(r, d, battery.specific_energy_wh_per_kg);
  EXPECT_SAME(r, d, calibration.hover_target_w);
  EXPECT_SAME(r, d, calibration.climb_target_w);
  EXPECT_SAME(r, d, calibration.level_target_w);
  EXPECT_SAME(r, d, calibration.climb_rate_mps);
  EXPECT_SAME(r, d, calibration.level_speed_mps);
  EXPECT_SAME(r, d, calibration.free);
}

TEST(ParamDefaultsTest, AnExperimentFileWithOnlyItsNameIsTheDefaultExperiment) {
  // An experiment needs no key, but an empty file is an error: it gives the default name.
  const ExperimentConfig r = ParseExperiment("name: paper\n", "e.yaml");
  const ExperimentConfig d;
  EXPECT_SAME(r, d, name);
  EXPECT_SAME(r, d, uav_count);
  EXPECT_SAME(r, d, steps);
  EXPECT_SAME(r, d, dt_s);
  EXPECT_SAME(r, d, train_scenarios);
  EXPECT_SAME(r, d, test_scenarios);
  EXPECT_SAME(r, d, ablation_uav_count);
  EXPECT_SAME(r, d, optimizer.nsga2.population);
  EXPECT_SAME(r, d, optimizer.generations);
  EXPECT_SAME(r, d, optimizer.nsga2.crossover_probability);
  EXPECT_SAME(r, d, optimizer.nsga2.mutation_probability);
  EXPECT_SAME(r, d, optimizer.nsga2.eta_c);
  EXPECT_SAME(r, d, optimizer.nsga2.eta_m);
  EXPECT_SAME(r, d, optimizer.nsga2.seed);
  EXPECT_SAME(r, d, optimizer.initial_gains);
}

}  // namespace
}  // namespace firetrack::config
