#include "dynamics/kinematic_fleet.hpp"

#include <stdexcept>
#include <string>

#include "core/param_table.hpp"

namespace firetrack::dynamics {

KinematicFleet::KinematicFleet(double collision_distance_m) : collision_distance_m_(collision_distance_m) {
  if (!(collision_distance_m >= 0.0)) {
    throw std::invalid_argument("KinematicFleet: collision_distance_m must be >= 0, got " +
                                core::FormatNumber(collision_distance_m));
  }
}

void KinematicFleet::Launch(std::span<const core::UavState> uavs) {
  in_contact_.assign(uavs.size() * uavs.size(), 0);
  new_contacts_.clear();
  v_sp_W_.assign(uavs.size(), core::Vec3::Zero());
}

void KinematicFleet::Advance(std::span<const core::Vec3> v_sp_W, double dt_s,
                             std::span<core::UavState> uavs) {
  if (v_sp_W.size() != uavs.size()) throw std::invalid_argument("KinematicFleet: size mismatch");
  const std::size_t n = uavs.size();
  if (in_contact_.size() != n * n) throw std::logic_error("KinematicFleet: Advance before Launch");
  for (std::size_t i = 0; i < n; ++i) {
    core::UavState& u = uavs[i];
    if (u.crashed) {
      u.v_WB.setZero();
      v_sp_W_[i].setZero();
      continue;
    }
    v_sp_W_[i] = v_sp_W[i];
    u.v_WB = v_sp_W[i];
    u.p_WB += dt_s * u.v_WB;
  }
  // Contacts between live UAVs: centres closer than the collision distance.
  new_contacts_.clear();
  const double contact2 = collision_distance_m_ * collision_distance_m_;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      char& contact = in_contact_[i * n + j];
      const bool now = !uavs[i].crashed && !uavs[j].crashed &&
                       (uavs[i].p_WB - uavs[j].p_WB).squaredNorm() < contact2;
      if (now && !contact) new_contacts_.emplace_back(static_cast<int>(i), static_cast<int>(j));
      contact = now;
    }
  }
}

core::Vec3 KinematicFleet::tracked_setpoint_W(int uav) const {
  if (uav < 0 || static_cast<std::size_t>(uav) >= v_sp_W_.size()) {
    throw std::out_of_range("KinematicFleet: no UAV " + std::to_string(uav) + " of " + std::to_string(v_sp_W_.size()));
  }
  return v_sp_W_[static_cast<std::size_t>(uav)];
}

}  // namespace firetrack::dynamics
