#pragma once
// The interface through which a rigid-body fleet (dynamics/) asks for the air velocity at each
// UAV (wind/'s WindField answers, wired by sim), without dynamics including wind
// (docs/design.md section 2: siblings meet only through core types).

#include "core/rigid_body_state.hpp"

namespace firetrack::core {

class WindSource {
 public:
  virtual ~WindSource() = default;
  /// Called at launch for every UAV: its streams go back to their start.
  virtual void Reset(int uav) = 0;
  /// The air velocity at UAV `uav` in `state` at t_s [s since launch], world frame [m/s],
  /// which the caller holds for the next dt_s [s]; then advances the UAV's streams by dt_s.
  /// Called for each UAV at t = 0, dt, 2 dt, ... while it flies.
  virtual Vec3 Sample(int uav, const RigidBodyState& state, double t_s, double dt_s) = 0;
};

}  // namespace firetrack::core
