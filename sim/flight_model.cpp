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

wind::WindFieldParams WindFieldOf(const Scenario& scenario, int replicate) {
  constexpr std::uint64_t kTurbulenceSalt = 0xD1B54A32D192ED03ull;   // apart from the launch jitter's streams
  wind::WindFieldParams w;
  w.mean_W = WindOnUavs_W(scenario);
  w.mean_direction_rad = scenario.fire.wind_direction_rad;
  w.turbulence = scenario.rigid_body.turbulence;
  w.shear = scenario.rigid_body.shear;
  w.gusts = scenario.rigid_body.gusts;
  w.seed = (scenario.fire.seed ^ kTurbulenceSalt) + kReplicateSeedStride * static_cast<std::uint64_t>(replicate);
  return w;
}

Fleet::Fleet(const Scenario& scenario, const FlightModel& model, int replicate) {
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
  p.wind_sample_hz = scenario.rigid_body.wind_sample_hz;
  auto fleet = std::make_unique<dynamics::RigidBodyFleet>(p, *controller_);
  wind_ = std::make_unique<wind::WindField>(WindFieldOf(scenario, replicate), scenario.fleet.uav_count);
  // A constant wind is params.wind_W: no source, no cost, the bits of a run without one.
  if (!wind_->IsConstant()) fleet->set_wind_source(wind_.get());
  rigid_ = fleet.get();
  if (model.energy == EnergyModel::kPhysical) {
    const int sample_every = std::max(
        1, static_cast<int>(std::lround(scenario.rigid_body.physics_hz / scenario.rigid_body.power_sample_hz)));
    physical_ = std::make_unique<PhysicalEnergy>(a, scenario.fleet.uav_count, sample_every);
    fleet->set_observer(physical_.get());
  }
  model_ = std::move(fleet);
}

Fleet::~Fleet() = default;

core::Vec3 Fleet::wind_W(int uav) const { return rigid_ != nullptr ? rigid_->wind_W(uav) : core::Vec3::Zero(); }

}  // namespace firetrack::sim
