#pragma once
// The interface through which a rigid-body fleet (dynamics/) asks a low-level controller
// (control/) for rotor commands every physics step, without either library including the
// other (docs/design.md section 2: they meet only through core types; sim wires them).

#include <optional>

#include "core/rigid_body_state.hpp"
#include "core/types.hpp"

namespace firetrack::core {

class FlightController {
 public:
  virtual ~FlightController() = default;
  /// Starts (or restarts) UAV `uav` from rest in `state`: clears its integrators and holds
  /// the yaw it has now.
  virtual void Reset(int uav, const RigidBodyState& state) = 0;
  /// Rotor speed commands [rad/s], order FR, RL, FL, RR, within the airframe's speed
  /// limits, for UAV `uav` in `state` flying towards the velocity setpoint v_sp_W
  /// (world frame [m/s]); h_s is the physics step [s].
  virtual Vec4 Update(int uav, const RigidBodyState& state, const Vec3& v_sp_W, double h_s) = 0;
  /// The velocity setpoint UAV `uav`'s velocity loop tracks after its last Update (world
  /// frame [m/s]) when the controller shapes the setpoints it is given (a jerk-limited
  /// S-curve towards them); nothing when it tracks them as given (the default).
  virtual std::optional<Vec3> shaped_setpoint_W(int /*uav*/) const { return std::nullopt; }
};

}  // namespace firetrack::core
