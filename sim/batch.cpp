#include "sim/batch.hpp"

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/param_table.hpp"
#include "sim/run_codec.hpp"

namespace firetrack::sim {

Scenario JobScenario(const RunContext& context, const Job& job) {
  if (job.scenario >= context.scenario_count()) {
    throw std::invalid_argument("job: no scenario " + std::to_string(job.scenario));
  }
  Scenario scenario = context.scenario(job.scenario);
  const int history_steps = context.history(job.scenario).steps();
  if (job.steps < 0 || job.steps > history_steps) {
    throw std::invalid_argument("job: " + std::to_string(job.steps) + " steps, the fire history of " +
                                scenario.name + " has " + std::to_string(history_steps));
  }
  if (job.steps > 0) scenario.steps = job.steps;
  for (const Override& o : job.overrides) {
    if (AffectsFireHistory(o.path)) {
      throw std::invalid_argument("job: the override " + o.path + " changes the fire, whose history is the context's");
    }
    if (!IsAirframePath(o.path)) ApplyScenarioOverride(o, scenario);
  }
  // The values each keep their key's range; together they must keep the checks between keys.
  if (!job.overrides.empty()) core::RequireValid("job", ScenarioVerdict(scenario));
  return scenario;
}

JobFlight ResolveJobFlight(const RunContext& context, const Job& job) {
  JobFlight out{JobScenario(context, job), nullptr, {job.dynamics, nullptr, job.energy, nullptr}};
  int index = -1;
  if (job.dynamics == Dynamics::kRigidBody) {
    // The job's airframe, else its scenario's.
    index = context.airframe_for(job.airframe, job.scenario);
    if (index < 0 || static_cast<std::size_t>(index) >= context.airframe_count()) {
      throw std::invalid_argument("job: rigid-body dynamics need an airframe, got index " + std::to_string(index));
    }
    out.airframe = std::make_unique<Airframe>(context.airframe(static_cast<std::size_t>(index)));
    out.flight.airframe = out.airframe.get();
  }
  for (const Override& o : job.overrides) {
    if (!IsAirframePath(o.path)) continue;
    if (!out.airframe) throw std::invalid_argument("job: the override " + o.path + " needs rigid-body dynamics");
    ApplyAirframeOverride(o, *out.airframe);
  }
  if (out.airframe && !job.overrides.empty()) core::RequireValid("job", AirframeVerdict(*out.airframe));
  if (out.airframe && job.energy == EnergyModel::kPhysical) {
    // The reference of the unsteady power: the context's curve for this airframe, rate and
    // airspeed range, flown by the first job that needs it.
    std::vector<Override> airframe_overrides;
    for (const Override& o : job.overrides) {
      if (IsAirframePath(o.path)) airframe_overrides.push_back(o);
    }
    out.flight.steady_power = &context.SteadyPower(*out.airframe, index, airframe_overrides,
                                                   out.scenario.rigid_body.physics_hz, SteadyPowerTop_mps(out.scenario));
  }
  return out;
}

RunResult RunJob(const RunContext& context, const Job& job, const std::function<void(int)>& progress) {
  const JobFlight f = ResolveJobFlight(context, job);
  RunOptions options{.record_trajectory = job.record.trajectory, .record_tracks = job.record.tracks,
                     .replicate = job.replicate, .progress = progress};
  return Fly(f.scenario, job.gains, context.history(job.scenario), f.flight, options);
}

std::vector<RunResult> RunBatch(const RunContext& context, const Batch& batch, exec::Executor& executor,
                                const exec::ProgressFunction& progress, const std::atomic<bool>* stop) {
  std::vector<exec::Payload> payloads;
  payloads.reserve(batch.size());
  for (const Job& job : batch) payloads.push_back(EncodeJob(job));
  // What every worker runs: the numbers of a job in, the numbers of its result out.
  const exec::JobFunction run = [&context, stop](std::span<const double> payload) {
    const Job job = DecodeJob(payload);
    std::function<void(int)> check;
    if (stop != nullptr) {
      if (stop->load()) throw BatchStopped();
      check = [stop](int) {
        if (stop->load()) throw BatchStopped();
      };
    }
    return EncodeRunResult(RunJob(context, job, check), job.record.summary_only);
  };
  const std::vector<exec::JobResult> done = executor.Map(payloads, run, progress);
  if (stop != nullptr && stop->load()) throw BatchStopped();
  exec::ThrowOnError(done, false, [&](std::size_t i) {
    const Job& job = batch[i];
    const std::string name = job.scenario < context.scenario_count() ? context.scenario(job.scenario).name : "?";
    return name + ", " + DynamicsName(job.dynamics) + ", " + EnergyModelName(job.energy);
  });
  std::vector<RunResult> results;
  results.reserve(batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i) {
    results.push_back(done[i].status == exec::JobStatus::kOk ? DecodeRunResult(done[i].values, batch[i], context)
                                                             : FailedRunResult(batch[i], context, done[i].error));
  }
  return results;
}

std::vector<MeanObjectives> EvaluateMeans(const RunContext& context, const std::vector<core::Gains>& gains,
                                          exec::Executor& executor, const Job& base) {
  const std::size_t n = context.scenario_count();
  Batch batch;
  batch.reserve(gains.size() * n);
  for (const core::Gains& g : gains) {
    for (std::size_t i = 0; i < n; ++i) {
      Job job = base;
      job.scenario = i;
      job.gains = g;
      job.record = {.summary_only = true};
      batch.push_back(job);
    }
  }
  const std::vector<RunResult> results = RunBatch(context, batch, executor);
  std::vector<MeanObjectives> means(gains.size());
  if (n == 0) return means;
  for (std::size_t g = 0; g < gains.size(); ++g) {
    // Summed in scenario order; a run that stopped with a RunError contributes FC = RE = 0.
    MeanObjectives& mean = means[g];
    for (std::size_t i = 0; i < n; ++i) {
      const RunResult& r = results[g * n + i];
      if (!r.failure.empty()) {
        ++mean.failed_runs;
        continue;
      }
      mean.coverage += r.metrics.coverage_final;
      mean.energy_remaining += base.dynamics == Dynamics::kRigidBody ? r.metrics.energy_remaining_uncrashed
                                                                     : r.metrics.energy_remaining;
      mean.crashed += r.metrics.crashed;
    }
    mean.coverage /= static_cast<double>(n);
    mean.energy_remaining /= static_cast<double>(n);
  }
  return means;
}

ObjectivesBatch MeanObjectivesFitness(const RunContext& context, exec::Executor& executor, const Job& base) {
  return [&context, &executor, base](const std::vector<std::vector<double>>& decision_vectors) {
    std::vector<core::Gains> gains;
    gains.reserve(decision_vectors.size());
    for (const std::vector<double>& x : decision_vectors) gains.push_back(core::Gains::FromGenes(x));
    std::vector<std::vector<double>> objectives;
    objectives.reserve(gains.size());
    for (const MeanObjectives& m : EvaluateMeans(context, gains, executor, base)) {
      objectives.push_back({-m.coverage, -m.energy_remaining});  // both minimised
    }
    return objectives;
  };
}

}  // namespace firetrack::sim
