#include "sim/flight_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/fleet_controller.hpp"
#include "dynamics/kinematic_fleet.hpp"
#include "dynamics/rigid_body_fleet.hpp"

namespace firetrack::sim {

core::Vec3 WindOnUavs_W(const Scenario& scenario) {
  const double speed = scenario.rigid_body.wind_on_uav_scale * scenario.fire.wind_speed_mps;
  const double theta = scenario.fire.wind_direction_rad;
  return core::Vec3(speed * std::cos(theta), speed * std::sin(theta), 0.0);
}

Fleet::Fleet(const Scenario& scenario, const FlightModel& model) {
  if (model.dynamics == Dynamics::kKinematic) {
    if (model.energy == EnergyModel::kPhysical) {
      throw std::invalid_argument("physical energy needs rigid-body dynamics (rotor speeds and air velocities)");
    }
    model_ = std::make_unique<dynamics::KinematicFleet>(scenario.fleet.collision_distance_m);
    return;
  }
  if (model.airframe == nullptr) throw std::invalid_argument("Fleet: rigid-body dynamics need an airframe");
  const Airframe& a = *model.airframe;
  controller_ = std::make_unique<control::FleetController>(a.controller, a.physics, scenario.fleet.uav_count);
  dynamics::RigidBodyFleetParams p;
  p.airframe = a.physics;
  p.physics_hz = scenario.rigid_body.physics_hz;
  p.wind_W = WindOnUavs_W(scenario);
  auto fleet = std::make_unique<dynamics::RigidBodyFleet>(p, *controller_);
  if (model.energy == EnergyModel::kPhysical) {
    const int sample_every = std::max(
        1, static_cast<int>(std::lround(scenario.rigid_body.physics_hz / scenario.rigid_body.power_sample_hz)));
    physical_ = std::make_unique<PhysicalEnergy>(a, p.wind_W, scenario.fleet.uav_count, sample_every);
    fleet->set_observer(physical_.get());
  }
  model_ = std::move(fleet);
}

Fleet::~Fleet() = default;

}  // namespace firetrack::sim
