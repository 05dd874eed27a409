#pragma once
// The paper's MoveAll: every UAV takes its setpoint velocity at once and moves p += v dt.

#include "dynamics/fleet_model.hpp"

namespace firetrack::dynamics {

class KinematicFleet final : public FleetModel {
 public:
  void Advance(std::span<const core::Vec3> v_sp_W, double dt_s,
               std::span<core::UavState> uavs) override;
};

}  // namespace firetrack::dynamics
