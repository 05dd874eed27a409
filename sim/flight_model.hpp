#pragma once
// Which dynamics fly a run, and the fleet model built from that choice.

#include <memory>
#include <string_view>

#include "core/flight_controller.hpp"
#include "core/gains.hpp"
#include "dynamics/fleet_model.hpp"
#include "fire/fire_history.hpp"
#include "sim/airframe.hpp"
#include "sim/physical_energy.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"

namespace firetrack::sim {

enum class Dynamics { kKinematic, kRigidBody };

/// "kinematic" | "rigid-body" (the CLI's --dynamics values and metrics.json's `dynamics`).
const char* DynamicsName(Dynamics d);

/// How a run pays for flight (DESIGN section 9): the paper's per-step constants, or rotor
/// power from every physics step into a battery (rigid body only).
enum class EnergyModel { kIdealised, kPhysical };

/// "idealised" | "physical" (the CLI's --energy values and metrics.json's `energy_model`).
const char* EnergyModelName(EnergyModel e);

struct FlightModel {
  Dynamics dynamics = Dynamics::kKinematic;
  const Airframe* airframe = nullptr;  // rigid body only, required there; must outlive the run
  EnergyModel energy = EnergyModel::kIdealised;  // kPhysical needs kRigidBody
};

/// A fleet model for `scenario` under `model` with everything it owns (for the rigid body:
/// its controllers and, under physical energy, the rotor power models and batteries that
/// watch it). Rigid body: the scenario's wind, times rigid_body.wind_on_uav_scale, blows on
/// the UAVs; physics at rigid_body.physics_hz. Throws std::invalid_argument for physical
/// energy under kinematic dynamics.
class Fleet {
 public:
  Fleet(const Scenario& scenario, const FlightModel& model);
  ~Fleet();
  Fleet(const Fleet&) = delete;
  Fleet& operator=(const Fleet&) = delete;

  dynamics::FleetModel& model() { return *model_; }
  /// The physical energy model watching the fleet, or nullptr under idealised energy.
  PhysicalEnergy* physical_energy() { return physical_.get(); }

 private:
  std::unique_ptr<core::FlightController> controller_;
  std::unique_ptr<PhysicalEnergy> physical_;
  std::unique_ptr<dynamics::FleetModel> model_;
};

/// The wind the UAVs feel in `scenario`, world frame [m/s].
core::Vec3 WindOnUavs_W(const Scenario& scenario);

/// RunSimulation under `model` (its energy model included); the metrics also name the
/// airframe and physics rate.
RunResult Fly(const Scenario& scenario, const core::Gains& gains, const fire::FireHistory& history,
              const FlightModel& model, const RunOptions& options = {});

}  // namespace firetrack::sim
