#include "sim/calibration_flights.hpp"

#include <stdexcept>

#include "exec/payload.hpp"
#include "sim/parameter_paths.hpp"

namespace firetrack::sim {

namespace {

std::vector<double> EncodeFlight(const SteadyFlightResult& f) {
  exec::PayloadWriter w;
  for (const core::Vec3* v : {&f.v_sp_W, &f.mean_v_WB}) w.Number(v->x()).Number(v->y()).Number(v->z());
  w.Number(f.mean_power_w).Number(f.first_half_power_w).Number(f.second_half_power_w);
  w.Number(f.mean_tilt_rad).Number(f.mean_rotor_speed_rad_s).Integer(f.physics_steps).Flag(f.crashed);
  return w.Take();
}

SteadyFlightResult DecodeFlight(std::span<const double> values) {
  exec::PayloadReader r(values);
  SteadyFlightResult f;
  for (core::Vec3* v : {&f.v_sp_W, &f.mean_v_WB}) {
    const double x = r.Number(), y = r.Number(), z = r.Number();
    *v = core::Vec3(x, y, z);
  }
  f.mean_power_w = r.Number();
  f.first_half_power_w = r.Number();
  f.second_half_power_w = r.Number();
  f.mean_tilt_rad = r.Number();
  f.mean_rotor_speed_rad_s = r.Number();
  f.physics_steps = r.Integer();
  f.crashed = r.Flag();
  if (!r.done()) throw std::invalid_argument("steady flight result: numbers left over");
  return f;
}

}  // namespace

CalibrationFlights::CalibrationFlights(const Airframe& base, std::vector<std::string> free,
                                       const SteadyFlightSettings& settings, exec::Executor& executor)
    : base_(base), free_(std::move(free)), settings_(settings), executor_(executor) {
  for (const std::string& path : free_) {
    if (const std::string problem = AirframePathProblem(base_, path); !problem.empty()) {
      throw std::invalid_argument("CalibrationFlights: " + problem);
    }
  }
}

Airframe CalibrationFlights::With(const std::vector<double>& x) const {
  if (x.size() != free_.size()) throw std::invalid_argument("CalibrationFlights: one value per free key");
  Airframe a = base_;
  for (std::size_t j = 0; j < free_.size(); ++j) SetAirframeValue(a, free_[j], x[j]);
  return a;
}

bool CalibrationFlights::Feasible(const std::vector<double>& x) const {
  if (x.size() != free_.size()) return false;
  for (std::size_t j = 0; j < free_.size(); ++j) {
    if (!AirframeKeyInfo(free_[j]).Accepts(x[j])) return false;
  }
  return !AirframeVerdict(With(x));
}

std::vector<std::vector<SteadyFlightResult>> CalibrationFlights::Fly(
    const std::vector<std::vector<double>>& points) const {
  // A job: the regime, then the point.
  std::vector<exec::Payload> payloads;
  for (const std::vector<double>& x : points) {
    for (int regime = 0; regime < kCalibrationRegimes; ++regime) {
      exec::Payload p{static_cast<double>(regime)};
      p.insert(p.end(), x.begin(), x.end());
      payloads.push_back(std::move(p));
    }
  }
  const exec::JobFunction job = [this](std::span<const double> p) {
    const auto regime = static_cast<CalibrationRegime>(static_cast<int>(p[0]));
    const Airframe a = With(std::vector<double>(p.begin() + 1, p.end()));
    return EncodeFlight(FlySteady(a, RegimeSetpoint_W(a, regime), settings_));
  };
  const std::vector<exec::JobResult> done = executor_.Map(payloads, job);
  exec::ThrowOnError(done, true, [&](std::size_t i) {
    return std::string(RegimeName(static_cast<CalibrationRegime>(i % kCalibrationRegimes))) + " flight of point " +
           std::to_string(i / kCalibrationRegimes);
  });
  std::vector<std::vector<SteadyFlightResult>> out(points.size());
  for (std::size_t i = 0; i < done.size(); ++i) out[i / kCalibrationRegimes].push_back(DecodeFlight(done[i].values));
  return out;
}

std::vector<std::vector<double>> CalibrationFlights::MeanPowers(const std::vector<std::vector<double>>& points) const {
  std::vector<std::vector<double>> out;
  for (const std::vector<SteadyFlightResult>& flights : Fly(points)) {
    std::vector<double> powers;
    for (const SteadyFlightResult& f : flights) powers.push_back(f.mean_power_w);
    out.push_back(std::move(powers));
  }
  return out;
}

}  // namespace firetrack::sim
