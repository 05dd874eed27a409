#include "dynamics/kinematic_fleet.hpp"

#include <stdexcept>

namespace firetrack::dynamics {

void KinematicFleet::Advance(std::span<const core::Vec3> v_sp_W, double dt_s,
                             std::span<core::UavState> uavs) {
  if (v_sp_W.size() != uavs.size()) throw std::invalid_argument("KinematicFleet: size mismatch");
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    core::UavState& u = uavs[i];
    if (u.crashed) {
      u.v_WB.setZero();
      continue;
    }
    u.v_WB = v_sp_W[i];
    u.p_WB += dt_s * u.v_WB;
  }
}

}  // namespace firetrack::dynamics
