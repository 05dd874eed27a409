#pragma once
// The one fleet interface both dynamics models implement (DESIGN section 7).

#include <span>

#include "core/types.hpp"
#include "core/uav_state.hpp"

namespace firetrack::dynamics {

class FleetModel {
 public:
  virtual ~FleetModel() = default;
  /// Advances every UAV that has not crashed by dt_s under its velocity setpoint v_sp_W
  /// (world frame, [m/s]); updates p_WB and v_WB. Crashed UAVs stay where they are.
  virtual void Advance(std::span<const core::Vec3> v_sp_W, double dt_s,
                       std::span<core::UavState> uavs) = 0;
};

}  // namespace firetrack::dynamics
