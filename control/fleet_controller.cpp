#include "control/fleet_controller.hpp"

#include <stdexcept>
#include <string>

namespace firetrack::control {

namespace {
constexpr int kMaxUavs = 100000;  // far above any fleet; catches a garbage count
}  // namespace

FleetController::FleetController(const CascadeParams& params, const core::AirframeParams& airframe,
                                 int uav_count) {
  if (uav_count < 1 || uav_count > kMaxUavs) {
    throw std::invalid_argument("FleetController: uav_count must be in [1, 100000]");
  }
  // One validated prototype, copied: every UAV flies the same gains and airframe.
  controllers_.assign(static_cast<std::size_t>(uav_count), CascadeController(params, airframe));
}

std::size_t FleetController::Index(int uav) const {
  if (uav < 0 || uav >= uav_count()) {
    throw std::out_of_range("FleetController: uav " + std::to_string(uav) + " not in [0, " +
                            std::to_string(uav_count()) + ")");
  }
  return static_cast<std::size_t>(uav);
}

void FleetController::Reset(int uav, const core::RigidBodyState& state) {
  controllers_[Index(uav)].Reset(state);
}

core::Vec4 FleetController::Update(int uav, const core::RigidBodyState& state,
                                   const core::Vec3& v_sp_W, double h_s) {
  return controllers_[Index(uav)].Update(state, v_sp_W, h_s);
}

std::optional<core::Vec3> FleetController::shaped_setpoint_W(int uav) const {
  const CascadeController& c = controllers_[Index(uav)];
  if (c.params().setpoint_shaping != SetpointShaping::kJerkLimited) return std::nullopt;
  return c.smoothing().velocity_W();
}

}  // namespace firetrack::control
