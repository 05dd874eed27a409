#pragma once
// The steady flights of `firetrack calibrate` through the batch seam (docs/design.md sections 9
// and 16): an airframe with its free keys (airframe key paths, calibration.free) set to a
// point, flown in the three calibration regimes; every (point, regime) flight one job of an
// executor, so the flights of a Jacobian's points run in parallel and give the same bits as
// one by one.

#include <string>
#include <vector>

#include "exec/executor.hpp"
#include "sim/airframe.hpp"
#include "sim/steady_flight.hpp"

namespace firetrack::sim {

class CalibrationFlights {
 public:
  /// `free`: airframe key paths (sim/parameter_paths.hpp) that can be set on `base` (not
  /// body.mass_kg when body.dry_mass_kg is given: std::invalid_argument). `base` and
  /// `executor` must outlive this object.
  CalibrationFlights(const Airframe& base, std::vector<std::string> free, const SteadyFlightSettings& settings,
                     exec::Executor& executor);

  /// `base` with the free keys set to x (in free's order). Throws std::invalid_argument for a
  /// value outside its key's range.
  Airframe With(const std::vector<double>& x) const;
  /// True when every x_j is inside its key's range and the airframe with them passes every
  /// check between keys (sim::AirframeVerdict): the points a fit may fly.
  bool Feasible(const std::vector<double>& x) const;

  /// The three regimes' flights at each point, one batch of 3 x points jobs; result k for
  /// point k, regimes in CalibrationRegime order. A crash throws exec::JobError.
  std::vector<std::vector<SteadyFlightResult>> Fly(const std::vector<std::vector<double>>& points) const;
  /// Their mean electrical powers [W] (optimizer::BatchPowerFunction's shape).
  std::vector<std::vector<double>> MeanPowers(const std::vector<std::vector<double>>& points) const;

  const std::vector<std::string>& free() const { return free_; }

 private:
  const Airframe& base_;
  std::vector<std::string> free_;
  SteadyFlightSettings settings_;
  exec::Executor& executor_;
};

}  // namespace firetrack::sim
