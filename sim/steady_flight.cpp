#include "sim/steady_flight.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/fleet_controller.hpp"
#include "core/error.hpp"
#include "core/param_table.hpp"
#include "core/uav_state.hpp"
#include "dynamics/rigid_body_fleet.hpp"
#include "energy/rotor_power.hpp"
#include "sim/physical_energy.hpp"

namespace firetrack::sim {
namespace {

constexpr double kSliceS = 1.0;  // the fleet advances, and the energy is booked, per 1 s

/// Forwards every physics step to PhysicalEnergy and, while `averaging`, sums the step's
/// electrical power, velocity, tilt and rotor speed, each weighted by the step length.
class SteadyObserver final : public core::PhysicsObserver {
 public:
  explicit SteadyObserver(PhysicalEnergy& energy) : energy_(energy) {}

  void OnPhysicsStep(int uav, const core::RigidBodyState& state, const core::Vec3& wind_W, double h_s) override {
    energy_.OnPhysicsStep(uav, state, wind_W, h_s);
    if (!averaging) return;
    energy_j[half] += energy_.rotor_power(uav).electrical_power_w() * h_s;
    time_s[half] += h_s;
    v_dt += state.v_WB * h_s;
    const double cos_tilt = std::clamp((state.q_WB * core::Vec3::UnitZ()).z(), -1.0, 1.0);
    tilt_dt += std::acos(cos_tilt) * h_s;
    rotor_dt += 0.25 * state.w_rotor_rad_s.sum() * h_s;
  }

  bool averaging = false;
  int half = 0;                          // 0: first half of the window, 1: second
  std::array<double, 2> energy_j{};      // electrical energy per half [J]
  std::array<double, 2> time_s{};        // time per half [s]
  core::Vec3 v_dt = core::Vec3::Zero();  // integral of v_WB [m]
  double tilt_dt = 0.0;                  // integral of the tilt [rad s]
  double rotor_dt = 0.0;                 // integral of the mean rotor speed [rad]

 private:
  PhysicalEnergy& energy_;
};

bool WholeSeconds(double t_s) { return std::isfinite(t_s) && t_s == std::round(t_s); }

}  // namespace

SteadyFlightResult FlySteady(const Airframe& airframe, const core::Vec3& v_sp_W,
                             const SteadyFlightSettings& settings) {
  if (!(settings.settle_s >= 0.0) || !WholeSeconds(settings.settle_s)) {
    throw std::invalid_argument("FlySteady: settle_s must be a whole number of seconds >= 0, got " +
                                core::FormatNumber(settings.settle_s));
  }
  if (!(settings.window_s >= kSliceS) || !WholeSeconds(settings.window_s)) {
    throw std::invalid_argument("FlySteady: window_s must be a whole number of seconds >= 1, got " +
                                core::FormatNumber(settings.window_s));
  }
  if (!(settings.start_altitude_m > 0.0) || !std::isfinite(settings.start_altitude_m)) {
    throw std::invalid_argument("FlySteady: start_altitude_m must be finite and > 0");
  }
  if (!v_sp_W.allFinite()) throw std::invalid_argument("FlySteady: the setpoint must be finite");

  // One UAV, its controller, the physical energy model watching every physics step.
  control::FleetController controller(airframe.controller, airframe.physics, 1);
  dynamics::RigidBodyFleet fleet(
      dynamics::RigidBodyFleetParams{airframe.physics, settings.physics_hz, core::Vec3::Zero()}, controller);
  PhysicalEnergy energy(airframe, 1);
  SteadyObserver observer(energy);
  fleet.set_observer(&observer);

  // Launched already moving at the setpoint, so only the trim is left to settle.
  std::vector<core::UavState> uavs(1);
  uavs[0].p_WB = core::Vec3(0.0, 0.0, settings.start_altitude_m);
  uavs[0].v_WB = v_sp_W;
  fleet.Launch(uavs);
  const std::vector<core::Vec3> v_sp{v_sp_W};

  const auto slices = [](double t_s) { return static_cast<int>(std::lround(t_s / kSliceS)); };
  const int settle_slices = slices(settings.settle_s);
  const int window_slices = slices(settings.window_s);
  for (int k = 0; k < settle_slices + window_slices; ++k) {
    const int in_window = k - settle_slices;
    observer.averaging = in_window >= 0;
    observer.half = 2 * in_window < window_slices ? 0 : 1;
    fleet.Advance(v_sp, kSliceS, uavs);
    energy.FinishStep(kSliceS);
    if (uavs[0].crashed) {
      throw core::RunError("steady flight at setpoint (" + core::FormatNumber(v_sp_W.x()) + ", " +
                           core::FormatNumber(v_sp_W.y()) + ", " + core::FormatNumber(v_sp_W.z()) +
                           ") m/s: the UAV crashed after " + std::to_string(k + 1) + " s");
    }
  }

  SteadyFlightResult r;
  r.v_sp_W = v_sp_W;
  const double window_time_s = observer.time_s[0] + observer.time_s[1];
  r.mean_power_w = (observer.energy_j[0] + observer.energy_j[1]) / window_time_s;
  r.first_half_power_w = observer.energy_j[0] / observer.time_s[0];
  r.second_half_power_w = observer.energy_j[1] / observer.time_s[1];
  r.mean_v_WB = observer.v_dt / window_time_s;
  r.mean_tilt_rad = observer.tilt_dt / window_time_s;
  r.mean_rotor_speed_rad_s = observer.rotor_dt / window_time_s;
  r.physics_steps = fleet.physics_steps();
  r.crashed = uavs[0].crashed;
  return r;
}

const char* RegimeName(CalibrationRegime regime) {
  switch (regime) {
    case CalibrationRegime::kHover: return "hover";
    case CalibrationRegime::kClimb: return "climb";
    case CalibrationRegime::kLevel: return "level";
  }
  return "?";
}

core::Vec3 RegimeSetpoint_W(const Airframe& airframe, CalibrationRegime regime) {
  switch (regime) {
    case CalibrationRegime::kHover: return core::Vec3::Zero();
    case CalibrationRegime::kClimb: return core::Vec3(0.0, 0.0, airframe.calibration.climb_rate_mps);
    case CalibrationRegime::kLevel: return core::Vec3(airframe.calibration.level_speed_mps, 0.0, 0.0);
  }
  return core::Vec3::Zero();
}

double RegimeTarget_w(const Airframe& airframe, CalibrationRegime regime) {
  switch (regime) {
    case CalibrationRegime::kHover: return airframe.calibration.hover_target_w;
    case CalibrationRegime::kClimb: return airframe.calibration.climb_target_w;
    case CalibrationRegime::kLevel: return airframe.calibration.level_target_w;
  }
  return 0.0;
}

std::vector<SteadyFlightResult> FlyCalibrationRegimes(const Airframe& airframe,
                                                      const SteadyFlightSettings& settings) {
  std::vector<SteadyFlightResult> out;
  for (int i = 0; i < kCalibrationRegimes; ++i) {
    out.push_back(FlySteady(airframe, RegimeSetpoint_W(airframe, static_cast<CalibrationRegime>(i)), settings));
  }
  return out;
}

std::vector<double> ModelCalibrationPowers_w(const Airframe& airframe) {
  std::vector<double> out;
  for (int i = 0; i < kCalibrationRegimes; ++i) {
    const core::Vec3 v = RegimeSetpoint_W(airframe, static_cast<CalibrationRegime>(i));
    out.push_back(energy::SteadyPower_w(airframe.power, airframe.physics, v.z(), v.x()));
  }
  return out;
}

}  // namespace firetrack::sim
