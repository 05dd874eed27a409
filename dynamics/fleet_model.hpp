#pragma once
// The one fleet interface both dynamics models implement (docs/design.md section 7).

#include <span>
#include <utility>

#include "core/types.hpp"
#include "core/uav_state.hpp"

namespace firetrack::dynamics {

/// A pair of UAV indices, first < second.
using UavPair = std::pair<int, int>;

class FleetModel {
 public:
  virtual ~FleetModel() = default;

  /// Places the fleet at its launch states (at rest, level); call once before the first
  /// Advance. Launching again starts a new flight.
  virtual void Launch(std::span<const core::UavState> uavs) = 0;

  /// Advances every UAV that has not crashed by dt_s under its velocity setpoint v_sp_W
  /// (world frame, [m/s]); updates p_WB, v_WB, q_WB and max_tilt_rad, and may crash a
  /// UAV (sets crashed and crash_cause). A UAV that is already crashed when Advance is
  /// called (for instance by an empty battery) stays at the position the caller gave it and
  /// takes no part in contacts from then on.
  virtual void Advance(std::span<const core::Vec3> v_sp_W, double dt_s,
                       std::span<core::UavState> uavs) = 0;

  /// Pairs of UAVs that came into contact during the last Advance, that is, touch at the
  /// end of it (or at some physics step within it) and did not touch at its start. Each
  /// contact is reported once, however long it lasts.
  virtual std::span<const UavPair> new_contacts() const = 0;

  /// The velocity setpoint UAV `uav`'s controller tracks at the end of the last Advance,
  /// world frame [m/s]: a controller that shapes its setpoint (jerk-limited S-curves) tracks
  /// the shaped one, any other the v_sp_W it was given (the kinematic model: v_sp_W). Zero
  /// for a UAV that was crashed when that Advance was called, and before the first Advance.
  /// Throws std::out_of_range unless 0 <= uav < the fleet's size.
  virtual core::Vec3 tracked_setpoint_W(int uav) const = 0;
};

}  // namespace firetrack::dynamics
