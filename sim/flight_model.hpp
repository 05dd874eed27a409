#pragma once
// Which dynamics fly a run and how it is paid for, and the fleet model built from that choice.

#include <cstdint>
#include <memory>

#include "core/flight_controller.hpp"
#include "dynamics/fleet_model.hpp"
#include "dynamics/rigid_body_fleet.hpp"
#include "sim/airframe.hpp"
#include "sim/model_kinds.hpp"
#include "sim/physical_energy.hpp"
#include "sim/scenario.hpp"
#include "sim/steady_power_curve.hpp"
#include "wind/wind_field.hpp"

namespace firetrack::sim {

struct FlightModel {
  Dynamics dynamics = Dynamics::kKinematic;
  const Airframe* airframe = nullptr;  // rigid body only, required there; must outlive the run
  EnergyModel energy = EnergyModel::kIdealised;  // kPhysical needs kRigidBody
  const SteadyPowerCurve* steady_power = nullptr;  // rigid body under physical energy: the airframe's
                                                   // steady-flight power by airspeed, for the run's
                                                   // unsteady power (null: not measured, metrics NaN);
                                                   // must outlive the run
};

/// A fleet model for `scenario` under `model` with everything it owns (for the rigid body:
/// its controllers and, under physical energy, the rotor power models and batteries that
/// watch it). Rigid body: the scenario's wind, times rigid_body.wind_on_uav_scale, blows on
/// the UAVs, with the scenario's turbulence, gusts and shear when it has them (WindFieldOf;
/// `replicate` picks the turbulence's streams); physics at rigid_body.physics_hz. Throws
/// std::invalid_argument for physical energy under kinematic dynamics, or rigid-body dynamics
/// without an airframe.
class Fleet {
 public:
  Fleet(const Scenario& scenario, const FlightModel& model, int replicate = 0);
  ~Fleet();
  Fleet(const Fleet&) = delete;
  Fleet& operator=(const Fleet&) = delete;

  dynamics::FleetModel& model() { return *model_; }
  /// The physical energy model watching the fleet, or nullptr under idealised energy.
  PhysicalEnergy* physical_energy() { return physical_.get(); }
  /// The wind on UAV `uav` during its last physics step, world frame [m/s] (kinematic: 0,
  /// the kinematic model feels no wind).
  core::Vec3 wind_W(int uav) const;
  /// The wind model of a rigid-body fleet (also when the wind is constant), else nullptr.
  const wind::WindField* wind_field() const { return wind_.get(); }

 private:
  std::unique_ptr<wind::WindField> wind_;
  const dynamics::RigidBodyFleet* rigid_ = nullptr;
  std::unique_ptr<core::FlightController> controller_;
  std::unique_ptr<PhysicalEnergy> physical_;
  std::unique_ptr<dynamics::FleetModel> model_;
};

/// Replicate r draws its streams (the launch jitter, the turbulence) from seeds offset by
/// r x this (2^64 / the golden ratio).
inline constexpr std::uint64_t kReplicateSeedStride = 0x9E3779B97F4A7C15ull;

/// The mean wind the UAVs feel in `scenario` (at the shear's reference height), world frame [m/s].
core::Vec3 WindOnUavs_W(const Scenario& scenario);

/// The wind model of `scenario`'s rigid-body UAVs: mean WindOnUavs_W, the scenario's
/// turbulence, shear and gusts, turbulence streams seeded from the scenario's seed and
/// `replicate` (replicate 0: the seed itself).
wind::WindFieldParams WindFieldOf(const Scenario& scenario, int replicate);

}  // namespace firetrack::sim
