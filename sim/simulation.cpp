#include "sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "sim/deployment.hpp"

namespace firetrack::sim {

namespace {

// field_mode smooth: UAV k's step before saturation (docs/model.md, "Field modes"): over the
// soft association's targets, or with centroid targets over the paper's one point.
core::Vec3 SmoothStep(const RunModel& m, const control::PotentialField& field, RunState& d, int k,
                      const control::PotentialFieldInput& in) {
  const double dt_s = m.scenario().dt_s;
  if (m.scenario().control.boundary_target == control::BoundaryTarget::kCentroid) {
    control::FieldJacobian stiffness = field.Jacobian(in);
    stiffness.xy += stiffness.xy_neighbours;  // a neighbour moves too: counted twice
    return control::PotentialField::ImplicitStep(field.Resultant(in), stiffness, dt_s, in.p_WB, m.scenario().aoi);
  }
  return SmoothFieldStep(field, d.soft_association, k, in, dt_s, m.scenario().aoi, d.soft_targets, d.soft_weights);
}

// 4: the potential field `field` of every live UAV, as the velocity command Advance saturates.
void ComputeCommands(const RunModel& m, const control::PotentialField& field, RunState& d,
                     std::span<core::Vec3> command_W) {
  const int n = m.uav_count();
  const core::BoundaryView b = m.history().Boundary(std::min(d.step, m.scenario().steps - 1));
  // The neighbour terms' magnitudes, each pair's and each UAV's once (the same bits).
  if (!b.empty()) d.association.ComputeNeighbourMagnitudes(field, d.uavs);
  const bool smooth = m.scenario().control.field_mode == control::FieldMode::kSmooth;
  if (smooth && !b.empty()) d.soft_association.Compute(b, d.uavs, m.scenario().control);
  for (int i = 0; i < n; ++i) {
    if (d.uavs[i].crashed || b.empty()) {
      command_W[i].setZero();  // no fire yet: hold position
      continue;
    }
    d.neighbour_p_W.clear();
    d.neighbour_nI.clear();
    for (int j : d.association.neighbours(i)) {
      d.neighbour_p_W.push_back(d.uavs[j].p_WB);
      d.neighbour_nI.push_back(d.association.covered_intensity(j));
    }
    control::PotentialFieldInput in;
    in.p_WB = d.uavs[i].p_WB;
    in.neighbour_p_WB = d.neighbour_p_W;
    in.neighbour_nI = d.neighbour_nI;
    in.neighbour_nd_magnitude = d.association.neighbour_nd_magnitude(i);
    in.neighbour_nI_magnitude = d.association.neighbour_nI_magnitude(i);
    in.targets = d.association.targets(i);
    in.target_weight = d.association.target_weight();
    const double dt_s = m.scenario().dt_s;
    const core::Vec3 step = smooth ? SmoothStep(m, field, d, i, in) : field.Resultant(in);
    if (!step.allFinite()) {
      throw core::RunError("step " + std::to_string(d.step) + ", UAV " + std::to_string(i) +
                           ": the potential field is not finite (gains too extreme for this state)");
    }
    // field_mode smooth: a first-order filter of the saturated step, which Advance saturates
    // again (a convex combination of two saturated setpoints is saturated; the altitude and
    // AOI clamps of this step hold for it).
    command_W[i] = smooth ? core::Vec3(d.v_sp_W[i] + kSmoothSetpointFilter *
                                                     (field.Setpoint(step, d.uavs[i].p_WB, m.scenario().aoi, dt_s) - d.v_sp_W[i]))
                          : step;
  }
}

// The step's trajectory rows and track points, when the options ask for them.
void Record(const RunModel& m, RunState& d) {
  const int n = m.uav_count();
  if (m.options().record_trajectory) {
    for (int i = 0; i < n; ++i) {
      const core::UavState& u = d.uavs[i];
      d.trajectory.push_back({d.step, i, u.p_WB, u.v_WB, d.v_sp_W[i], u.energy_j, d.energy.step_power_w(i),
                              d.energy.soc(i), d.energy.voltage_v(i), TiltOf_rad(u.q_WB),
                              d.energy.idealised_energy_j(i), d.fleet.wind_W(i),
                              d.fleet.model().tracked_setpoint_W(i)});
    }
  }
  if (m.options().record_tracks) {
    for (int i = 0; i < n; ++i) d.tracks[i].push_back(d.uavs[i].p_WB.head<2>());
  }
}

// What the metrics need of the run: the field's saturation, the step, the wind on the UAVs
// and, rigid body, the tilts and the steady-flight power curve.
MetricsAccumulatorOptions MetricsParamsOf(const RunModel& m, const Fleet& fleet) {
  const bool rigid = m.flight().dynamics == Dynamics::kRigidBody;
  return {.max_speed_mps = m.scenario().control.max_speed_mps,
          .sample_tilts = rigid,
          .steady_power = rigid && m.flight().energy == EnergyModel::kPhysical ? m.flight().steady_power : nullptr,
          .wind = fleet.wind_field(),
          .dt_s = m.scenario().dt_s};
}

}  // namespace

std::vector<core::UavState> DeployFleet(const Scenario& scenario, int replicate) {
  const FleetParams& f = scenario.fleet;
  const core::Vec2 centre = f.launch_at_ignition ? scenario.fire.ignition_center_m : f.launch_center_m;
  std::vector<core::UavState> uavs(f.uav_count);
  std::vector<core::Vec2> xy = HexagonalPacking(f.uav_count, f.start_altitude_m, centre);
  if (replicate > 0) {
    core::Rng rng(scenario.fire.seed + kReplicateSeedStride * static_cast<std::uint64_t>(replicate));
    for (core::Vec2& p : xy) {
      p.x() += rng.Normal(0.0, kLaunchJitterM);
      p.y() += rng.Normal(0.0, kLaunchJitterM);
    }
  }
  for (int i = 0; i < f.uav_count; ++i) {
    // A packing larger than the AOI is pulled inside it (documented in docs/model.md).
    const double x = std::clamp(xy[i].x(), 0.0, scenario.aoi.size_x_m);
    const double y = std::clamp(xy[i].y(), 0.0, scenario.aoi.size_y_m);
    uavs[i].p_WB = core::Vec3(x, y, f.start_altitude_m);
    uavs[i].energy_j = scenario.energy.initial_energy_j;
  }
  return uavs;
}

RunModel::RunModel(const Scenario& scenario, const core::Gains& gains, const fire::FireHistory& history,
                   const FlightModel& flight, RunOptions options)
    : scenario_(scenario), history_(history), field_(scenario.control, gains), flight_(flight),
      options_(std::move(options)) {
  if (history.steps() < scenario.steps) {
    throw std::invalid_argument("RunModel: fire history has " + std::to_string(history.steps()) +
                                " steps, scenario needs " + std::to_string(scenario.steps));
  }
}

RunState::RunState(const RunModel& model)
    : fleet(model.scenario(), model.flight(), model.options().replicate),
      uavs(DeployFleet(model.scenario(), model.options().replicate)),
      v_sp_W(uavs.size(), core::Vec3::Zero()),
      p_start_W(uavs.size(), core::Vec3::Zero()),
      dp_W(uavs.size(), core::Vec3::Zero()),
      was_live(uavs.size(), 1),
      command_W(uavs.size(), core::Vec3::Zero()),
      energy(model.scenario().energy, model.uav_count(), fleet.physical_energy(), model.scenario().steps),
      metrics(model.uav_count(), MetricsParamsOf(model, fleet)) {
  for (core::UavState& u : uavs) u.energy_j = energy.initial_energy_j();
  if (model.options().record_tracks) {
    tracks.resize(uavs.size());
    for (std::size_t i = 0; i < uavs.size(); ++i) tracks[i].push_back(uavs[i].p_WB.head<2>());
  }
  if (model.options().record_trajectory) trajectory.reserve(static_cast<std::size_t>(model.scenario().steps) * uavs.size());
  fleet.model().Launch(uavs);
}

void Associate(const RunModel& m, RunState& d) {
  // 1-3: the fire's B(k) (precomputed; after the last step, the last one), association and
  // neighbours.
  d.association.Compute(m.history().Boundary(std::min(d.step, m.scenario().steps - 1)), d.uavs, m.scenario().control);
}

void FieldCommands(const RunModel& m, const control::PotentialField& field, RunState& d,
                   std::span<core::Vec3> command_W) {
  if (command_W.size() != d.uavs.size()) throw std::invalid_argument("FieldCommands: one command per UAV");
  ComputeCommands(m, field, d, command_W);
}

void Advance(const RunModel& m, RunState& d, std::span<const core::Vec3> command_W) {
  if (command_W.size() != d.uavs.size()) throw std::invalid_argument("Advance: one command per UAV");
  if (d.step >= m.scenario().steps) throw std::logic_error("Advance: the run's last step is done");
  const core::BoundaryView b = m.history().Boundary(d.step);
  const double dt_s = m.scenario().dt_s;
  // 4: the commands, saturated (a crashed UAV's is zero).
  for (std::size_t i = 0; i < d.uavs.size(); ++i) {
    d.p_start_W[i] = d.uavs[i].p_WB;
    d.was_live[i] = d.uavs[i].crashed ? 0 : 1;
    d.v_sp_W[i] = d.uavs[i].crashed ? core::Vec3::Zero()
                                    : m.field().Setpoint(command_W[i], d.uavs[i].p_WB, m.scenario().aoi, dt_s);
  }
  // 5: MoveAll.
  d.fleet.model().Advance(d.v_sp_W, dt_s, d.uavs);
  for (std::size_t i = 0; i < d.uavs.size(); ++i) d.dp_W[i] = d.uavs[i].p_WB - d.p_start_W[i];
  // 6: motion, energy (which may land a UAV), then crashes, coverage of B(k), contacts and
  // the time beyond the AOI.
  d.metrics.AddMotion(d.was_live, d.dp_W, d.uavs, d.v_sp_W);
  d.energy.PayStep(dt_s, d.was_live, d.dp_W, d.uavs);
  d.metrics.AddStepEnd(d.step, d.was_live, d.uavs, b, static_cast<int>(d.fleet.model().new_contacts().size()));
  d.metrics.AddTimeOutside(d.uavs, m.scenario().aoi, dt_s);
  Record(m, d);
  ++d.step;
}

void Step(const RunModel& m, RunState& d) {
  Associate(m, d);
  ComputeCommands(m, m.field(), d, d.command_W);
  Advance(m, d, d.command_W);
}

RunMetrics MetricsOf(const RunModel& m, const RunState& d) {
  RunMetrics metrics = d.metrics.Finish(d.step, d.uavs);
  d.energy.Finish(d.uavs, metrics);
  metrics.scenario = m.scenario().name;
  metrics.dt_s = m.scenario().dt_s;
  metrics.dynamics = m.flight().dynamics;
  metrics.energy_model = m.flight().energy;
  metrics.field_mode = m.scenario().control.field_mode;
  metrics.replicate = m.options().replicate;
  if (m.flight().dynamics == Dynamics::kRigidBody) {
    metrics.physics_hz = m.scenario().rigid_body.physics_hz;
    metrics.airframe = m.flight().airframe->name;
    const double z = m.scenario().fleet.start_altitude_m;
    const wind::DrydenScales scales = d.fleet.wind_field()->ScalesAt(z);
    metrics.turbulence = {d.fleet.wind_field()->w20_mps(), z, scales.length_u_m, scales.length_w_m,
                          scales.sigma_u_mps, scales.sigma_w_mps};
  }
  return metrics;
}

RunResult Finish(const RunModel& m, RunState& d) {
  RunResult r;
  r.metrics = MetricsOf(m, d);
  r.trajectory = std::move(d.trajectory);
  r.tracks = std::move(d.tracks);
  r.fleet_energy = d.energy.TakeSeries();
  return r;
}

RunResult Fly(const Scenario& scenario, const core::Gains& gains, const fire::FireHistory& history,
              const FlightModel& flight, const RunOptions& options) {
  const RunModel model(scenario, gains, history, flight, options);
  RunState state(model);
  const auto wall_start = std::chrono::steady_clock::now();
  while (state.step < scenario.steps) {
    Step(model, state);
    if (options.progress) options.progress(state.step);
  }
  RunResult result = Finish(model, state);
  result.metrics.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace firetrack::sim
