#include "sim/steady_power_curve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/error.hpp"
#include "core/param_table.hpp"
#include "sim/flight_model.hpp"
#include "sim/steady_flight.hpp"

namespace firetrack::sim {

namespace {
// A steady flight whose mean speed misses its setpoint by more than this did not fly it [m/s].
constexpr double kSteadySpeedTolMps = 0.01;
}  // namespace

SteadyPowerCurve::SteadyPowerCurve(std::vector<double> speeds_mps, std::vector<double> powers_w)
    : speeds_mps_(std::move(speeds_mps)), powers_w_(std::move(powers_w)) {
  if (speeds_mps_.size() < 2 || speeds_mps_.size() != powers_w_.size()) {
    throw std::invalid_argument("SteadyPowerCurve: needs >= 2 points, as many speeds as powers");
  }
  if (speeds_mps_.front() != 0.0) throw std::invalid_argument("SteadyPowerCurve: the first speed must be 0");
  for (std::size_t i = 0; i < speeds_mps_.size(); ++i) {
    if (!std::isfinite(speeds_mps_[i]) || !std::isfinite(powers_w_[i]) ||
        (i > 0 && !(speeds_mps_[i] > speeds_mps_[i - 1]))) {
      throw std::invalid_argument("SteadyPowerCurve: speeds must increase strictly, powers be finite");
    }
  }
}

SteadyPowerCurve SteadyPowerCurve::Fly(const Airframe& airframe, double physics_hz, double top_mps) {
  if (!(top_mps > 0.0) || !std::isfinite(top_mps)) {
    throw std::invalid_argument("SteadyPowerCurve: top speed must be finite and > 0, got " + core::FormatNumber(top_mps));
  }
  SteadyFlightSettings settings;
  settings.physics_hz = physics_hz;
  const int points = static_cast<int>(std::ceil(top_mps / kSteadyPowerGridStepMps)) + 1;
  std::vector<double> speeds, powers;
  for (int i = 0; i < points; ++i) {
    // Integer multiples of the step: the grid has the same bits on every rank.
    const double v = i * kSteadyPowerGridStepMps;
    SteadyFlightResult f;
    try {
      f = FlySteady(airframe, core::Vec3(v, 0.0, 0.0), settings);
    } catch (const core::RunError&) {
      if (i < 2) throw;  // not even a curve: the run cannot be measured
      break;             // beyond what the airframe can fly: the curve ends here
    }
    // An airspeed the airframe cannot hold (its tilt limit against its drag) ends the curve.
    if (i >= 2 && std::abs(f.mean_v_WB.x() - v) > kSteadySpeedTolMps) break;
    speeds.push_back(v);
    powers.push_back(f.mean_power_w);
  }
  return SteadyPowerCurve(std::move(speeds), std::move(powers));
}

double SteadyPowerCurve::Power_w(double v_mps) const {
  // The segment [i, i + 1] holding v, the last one beyond the grid.
  const auto it = std::upper_bound(speeds_mps_.begin(), speeds_mps_.end(), v_mps);
  const std::size_t hi = std::clamp<std::size_t>(static_cast<std::size_t>(it - speeds_mps_.begin()), 1,
                                                 speeds_mps_.size() - 1);
  const std::size_t lo = hi - 1;
  const double s = (v_mps - speeds_mps_[lo]) / (speeds_mps_[hi] - speeds_mps_[lo]);
  return powers_w_[lo] + s * (powers_w_[hi] - powers_w_[lo]);
}

double SteadyPowerTop_mps(const Scenario& scenario) {
  return scenario.control.max_speed_mps + WindOnUavs_W(scenario).norm() + kSteadyPowerMarginMps;
}

}  // namespace firetrack::sim
