#pragma once
// The core::FlightController of a fleet: one CascadeController per UAV, addressed by index.

#include <vector>

#include "control/cascade_controller.hpp"
#include "control/cascade_params.hpp"
#include "core/airframe_params.hpp"
#include "core/flight_controller.hpp"

namespace firetrack::control {

class FleetController final : public core::FlightController {
 public:
  /// Throws std::invalid_argument if uav_count is outside [1, 100000] or a parameter is
  /// out of range (see CascadeController).
  FleetController(const CascadeParams& params, const core::AirframeParams& airframe, int uav_count);

  /// Throw std::out_of_range unless 0 <= uav < uav_count().
  void Reset(int uav, const core::RigidBodyState& state) override;
  core::Vec4 Update(int uav, const core::RigidBodyState& state, const core::Vec3& v_sp_W,
                    double h_s) override;
  /// With jerk-limited setpoint shaping, UAV `uav`'s shaped velocity (its VelocitySmoothing's);
  /// nothing without shaping.
  std::optional<core::Vec3> shaped_setpoint_W(int uav) const override;

  int uav_count() const { return static_cast<int>(controllers_.size()); }
  /// The controller of UAV `uav` (for diagnostics); throws std::out_of_range.
  const CascadeController& controller(int uav) const { return controllers_.at(Index(uav)); }

 private:
  std::size_t Index(int uav) const;

  std::vector<CascadeController> controllers_;  // one per UAV, by index
};

}  // namespace firetrack::control
