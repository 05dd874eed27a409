#pragma once
// The interface through which a rigid-body fleet (dynamics/) shows every physics step of
// every UAV to a watcher such as the physical energy model (energy/, wired by sim), without
// dynamics including energy (docs/design.md section 2: siblings meet only through core types).

#include "core/rigid_body_state.hpp"

namespace firetrack::core {

class PhysicsObserver {
 public:
  virtual ~PhysicsObserver() = default;
  /// Called once per physics step for every live UAV, after its rotor speeds for the step
  /// are set and before the step is integrated: `state` holds the pose and velocities at
  /// the start of the step and the rotor speeds whose thrust acts during it; wind_W is the
  /// air velocity at the UAV during the step (world frame [m/s]), the one its drag sees;
  /// h_s is the step [s]. A UAV that crashes stops being reported from the step after.
  virtual void OnPhysicsStep(int uav, const RigidBodyState& state, const Vec3& wind_W, double h_s) = 0;
};

}  // namespace firetrack::core
