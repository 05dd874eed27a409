#include "sim/run_codec.hpp"

#include <stdexcept>

#include "exec/payload.hpp"

namespace firetrack::sim {

namespace {

void WriteState(exec::PayloadWriter& w, const core::UavState& u) {
  for (const core::Vec3* v : {&u.p_WB, &u.v_WB}) w.Number(v->x()).Number(v->y()).Number(v->z());
  w.Number(u.q_WB.w()).Number(u.q_WB.x()).Number(u.q_WB.y()).Number(u.q_WB.z());
  w.Number(u.max_tilt_rad).Number(u.energy_j).Flag(u.crashed).Integer(static_cast<int>(u.crash_cause));
}

core::Vec3 ReadVec3(exec::PayloadReader& r) {
  const double x = r.Number(), y = r.Number(), z = r.Number();
  return {x, y, z};
}

core::CrashCause ReadCause(exec::PayloadReader& r) {
  const long long c = r.Integer();
  if (c < 0 || c > static_cast<int>(core::CrashCause::kEnergy)) throw std::invalid_argument("result: bad crash cause");
  return static_cast<core::CrashCause>(c);
}

core::UavState ReadState(exec::PayloadReader& r) {
  core::UavState u;
  u.p_WB = ReadVec3(r);
  u.v_WB = ReadVec3(r);
  const double w = r.Number(), x = r.Number(), y = r.Number(), z = r.Number();
  u.q_WB = core::Quat(w, x, y, z);
  u.max_tilt_rad = r.Number();
  u.energy_j = r.Number();
  u.crashed = r.Flag();
  u.crash_cause = ReadCause(r);
  return u;
}

void WriteSummary(exec::PayloadWriter& w, const UavSummary& s) {
  w.Number(s.energy_initial_j).Number(s.energy_remaining_j).Number(s.distance_m).Flag(s.crashed);
  w.Integer(s.crashed_step).Integer(static_cast<int>(s.crash_cause)).Number(s.tracking_error_mps);
  w.Number(s.max_tilt_rad).Integer(s.live_steps).Number(s.mean_power_w).Number(s.soc_final);
  w.Number(s.battery_losses_j).Integer(static_cast<int>(s.battery_empty_cause)).Number(s.time_outside_aoi_s);
  w.Number(s.setpoint_reversal_fraction).Number(s.setpoint_saturation_fraction);
  w.Number(s.steady_power_w).Number(s.unsteady_power_w);
  WriteState(w, s.final_state);
}

UavSummary ReadSummary(exec::PayloadReader& r) {
  UavSummary s;
  s.energy_initial_j = r.Number();
  s.energy_remaining_j = r.Number();
  s.distance_m = r.Number();
  s.crashed = r.Flag();
  s.crashed_step = static_cast<int>(r.Integer());
  s.crash_cause = ReadCause(r);
  s.tracking_error_mps = r.Number();
  s.max_tilt_rad = r.Number();
  s.live_steps = static_cast<int>(r.Integer());
  s.mean_power_w = r.Number();
  s.soc_final = r.Number();
  s.battery_losses_j = r.Number();
  const long long cause = r.Integer();
  if (cause < 0 || cause > static_cast<int>(energy::BatteryEmptyCause::kPowerUndeliverable)) {
    throw std::invalid_argument("result: bad battery empty cause");
  }
  s.battery_empty_cause = static_cast<energy::BatteryEmptyCause>(cause);
  s.time_outside_aoi_s = r.Number();
  for (double* v : {&s.setpoint_reversal_fraction, &s.setpoint_saturation_fraction, &s.steady_power_w,
                    &s.unsteady_power_w}) {
    *v = r.Number();
  }
  s.final_state = ReadState(r);
  return s;
}

// The scalar metrics, in the order of RunMetrics.
void WriteScalars(exec::PayloadWriter& w, const RunMetrics& m) {
  w.Integer(m.uav_count).Integer(m.steps).Number(m.dt_s);
  w.Integer(static_cast<int>(m.dynamics)).Integer(static_cast<int>(m.energy_model));
  w.Integer(static_cast<int>(m.field_mode)).Integer(m.replicate);
  w.Number(m.coverage_final).Number(m.coverage_mean).Number(m.coverage_points_final);
  w.Number(m.energy_remaining).Number(m.energy_remaining_idealised).Number(m.energy_remaining_physical);
  w.Number(m.energy_remaining_uncrashed);
  w.Number(m.mean_power_w).Integer(m.collisions).Integer(m.crashed).Number(m.min_separation_m);
  w.Number(m.distance_flown_m).Number(m.tracking_error_mps).Number(m.max_tilt_rad).Number(m.time_outside_aoi_s);
  w.Number(m.setpoint_reversal_fraction).Number(m.setpoint_saturation_fraction);
  w.Number(m.tilt_p50_rad).Number(m.tilt_p90_rad).Number(m.steady_power_w).Number(m.unsteady_power_w);
  w.Number(m.physics_hz).Number(m.wall_time_s);
  const TurbulenceSummary& t = m.turbulence;
  w.Number(t.w20_mps).Number(t.height_m).Number(t.length_u_m).Number(t.length_w_m).Number(t.sigma_u_mps);
  w.Number(t.sigma_w_mps);
}

void ReadScalars(exec::PayloadReader& r, RunMetrics& m) {
  m.uav_count = static_cast<int>(r.Integer());
  m.steps = static_cast<int>(r.Integer());
  m.dt_s = r.Number();
  const long long dynamics = r.Integer(), energy = r.Integer();
  if (dynamics < 0 || dynamics > 1 || energy < 0 || energy > 1) throw std::invalid_argument("result: bad model");
  m.dynamics = static_cast<Dynamics>(dynamics);
  m.energy_model = static_cast<EnergyModel>(energy);
  const long long field_mode = r.Integer(), replicate = r.Integer();
  if (field_mode < 0 || field_mode > 1 || replicate < 0 || replicate > 1000000) {
    throw std::invalid_argument("result: bad field mode or replicate");
  }
  m.field_mode = static_cast<control::FieldMode>(field_mode);
  m.replicate = static_cast<int>(replicate);
  for (double* v : {&m.coverage_final, &m.coverage_mean, &m.coverage_points_final, &m.energy_remaining,
                    &m.energy_remaining_idealised, &m.energy_remaining_physical, &m.energy_remaining_uncrashed,
                    &m.mean_power_w}) {
    *v = r.Number();
  }
  m.collisions = static_cast<int>(r.Integer());
  m.crashed = static_cast<int>(r.Integer());
  for (double* v : {&m.min_separation_m, &m.distance_flown_m, &m.tracking_error_mps, &m.max_tilt_rad,
                    &m.time_outside_aoi_s, &m.setpoint_reversal_fraction, &m.setpoint_saturation_fraction,
                    &m.tilt_p50_rad, &m.tilt_p90_rad, &m.steady_power_w, &m.unsteady_power_w, &m.physics_hz,
                    &m.wall_time_s}) {
    *v = r.Number();
  }
  TurbulenceSummary& t = m.turbulence;
  for (double* v : {&t.w20_mps, &t.height_m, &t.length_u_m, &t.length_w_m, &t.sigma_u_mps, &t.sigma_w_mps}) {
    *v = r.Number();
  }
}

void WriteTrajectory(exec::PayloadWriter& w, const std::vector<TrajectorySample>& rows) {
  w.Integer(static_cast<long long>(rows.size()));
  for (const TrajectorySample& t : rows) {
    w.Integer(t.step).Integer(t.uav);
    for (const core::Vec3* v : {&t.p_WB, &t.v_WB, &t.v_sp_W, &t.wind_W, &t.v_shaped_W}) {
      w.Number(v->x()).Number(v->y()).Number(v->z());
    }
    w.Number(t.energy_j).Number(t.power_w).Number(t.soc).Number(t.voltage_v);
    w.Number(t.tilt_rad).Number(t.energy_idealised_j);
  }
}

std::vector<TrajectorySample> ReadTrajectory(exec::PayloadReader& r) {
  std::vector<TrajectorySample> rows(static_cast<std::size_t>(r.Size()));
  for (TrajectorySample& t : rows) {
    t.step = static_cast<int>(r.Integer());
    t.uav = static_cast<int>(r.Integer());
    t.p_WB = ReadVec3(r);
    t.v_WB = ReadVec3(r);
    t.v_sp_W = ReadVec3(r);
    t.wind_W = ReadVec3(r);
    t.v_shaped_W = ReadVec3(r);
    t.energy_j = r.Number();
    t.power_w = r.Number();
    t.soc = r.Number();
    t.voltage_v = r.Number();
    t.tilt_rad = r.Number();
    t.energy_idealised_j = r.Number();
  }
  return rows;
}

}  // namespace

std::vector<double> EncodeRunResult(const RunResult& result, bool summary_only) {
  exec::PayloadWriter w;
  WriteScalars(w, result.metrics);
  w.Flag(summary_only);
  if (summary_only) return w.Take();
  w.Integer(static_cast<long long>(result.metrics.per_uav.size()));
  for (const UavSummary& s : result.metrics.per_uav) WriteSummary(w, s);
  const FleetEnergySeries& e = result.fleet_energy;
  w.Numbers(e.energy_j).Numbers(e.energy_idealised_j).Numbers(e.power_w).Numbers(e.power_idealised_w);
  w.Integer(static_cast<long long>(result.tracks.size()));
  for (const std::vector<core::Vec2>& track : result.tracks) {
    w.Integer(static_cast<long long>(track.size()));
    for (const core::Vec2& p : track) w.Number(p.x()).Number(p.y());
  }
  WriteTrajectory(w, result.trajectory);
  return w.Take();
}

RunResult DecodeRunResult(std::span<const double> values, const Job& job, const RunContext& context) {
  exec::PayloadReader r(values);
  RunResult result;
  RunMetrics& m = result.metrics;
  ReadScalars(r, m);
  m.scenario = context.scenario(job.scenario).name;
  if (job.dynamics == Dynamics::kRigidBody) {
    m.airframe = context.airframe(static_cast<std::size_t>(context.airframe_for(job.airframe, job.scenario))).name;
  }
  if (r.Flag()) return result;  // summary only
  m.per_uav.resize(static_cast<std::size_t>(r.Size()));
  for (UavSummary& s : m.per_uav) s = ReadSummary(r);
  FleetEnergySeries& e = result.fleet_energy;
  for (std::vector<double>* v : {&e.energy_j, &e.energy_idealised_j, &e.power_w, &e.power_idealised_w}) {
    *v = r.Numbers();
  }
  result.tracks.resize(static_cast<std::size_t>(r.Size()));
  for (std::vector<core::Vec2>& track : result.tracks) {
    track.resize(static_cast<std::size_t>(r.Size()));
    for (core::Vec2& p : track) {
      const double x = r.Number();
      p = core::Vec2(x, r.Number());
    }
  }
  result.trajectory = ReadTrajectory(r);
  if (!r.done()) throw std::invalid_argument("result: numbers left over");
  return result;
}

RunResult FailedRunResult(const Job& job, const RunContext& context, const std::string& failure) {
  RunResult r;
  r.failure = failure;
  const Scenario& s = context.scenario(job.scenario);
  r.metrics.scenario = s.name;
  r.metrics.uav_count = s.fleet.uav_count;
  r.metrics.steps = job.steps > 0 ? job.steps : s.steps;
  r.metrics.dt_s = s.dt_s;
  r.metrics.dynamics = job.dynamics;
  r.metrics.energy_model = job.energy;
  const int airframe = job.scenario < context.scenario_count() ? context.airframe_for(job.airframe, job.scenario) : -1;
  if (job.dynamics == Dynamics::kRigidBody && airframe >= 0 && static_cast<std::size_t>(airframe) < context.airframe_count()) {
    r.metrics.airframe = context.airframe(static_cast<std::size_t>(airframe)).name;
  }
  return r;
}

}  // namespace firetrack::sim
