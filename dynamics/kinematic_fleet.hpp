#pragma once
// The paper's MoveAll: every UAV takes its setpoint velocity at once and moves p += v dt.

#include <vector>

#include "dynamics/fleet_model.hpp"

namespace firetrack::dynamics {

class KinematicFleet final : public FleetModel {
 public:
  /// UAV centres closer than `collision_distance_m` [m] after a step are in contact.
  explicit KinematicFleet(double collision_distance_m = 0.5);

  void Launch(std::span<const core::UavState> uavs) override;
  void Advance(std::span<const core::Vec3> v_sp_W, double dt_s,
               std::span<core::UavState> uavs) override;
  std::span<const UavPair> new_contacts() const override { return new_contacts_; }
  core::Vec3 tracked_setpoint_W(int uav) const override;

 private:
  double collision_distance_m_;
  std::vector<char> in_contact_;        // n x n, upper triangle: pair (i, j) touches now
  std::vector<UavPair> new_contacts_;   // of the last Advance
  std::vector<core::Vec3> v_sp_W_;      // per UAV: the last Advance's setpoint (zero if crashed then) [m/s]
};

}  // namespace firetrack::dynamics
