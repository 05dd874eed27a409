#pragma once
// Batches of runs through the batch seam (docs/design.md section 16): every job of a batch becomes a
// payload of numbers, an executor (exec/) runs them on threads or, later, MPI ranks, and the
// results come back by index, so nothing depends on the executor or its worker count.
// evaluate, reproduce and evolve's fitness all run their flights this way.

#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/gains.hpp"
#include "exec/executor.hpp"
#include "sim/job.hpp"
#include "sim/run_context.hpp"
#include "sim/simulation.hpp"

namespace firetrack::sim {

/// The scenario `job` flies: the context's, with the job's steps and scenario overrides.
/// Throws std::invalid_argument like RunJob.
Scenario JobScenario(const RunContext& context, const Job& job);

/// What RunJob flies for `job`: its scenario (JobScenario), for a rigid body its airframe with
/// the job's airframe overrides (checked), and the flight model over them (under physical
/// energy with the context's steady-power curve). The airframe is held by pointer, so a moved
/// JobFlight's flight model still points at it. Throws like RunJob.
struct JobFlight {
  Scenario scenario;
  std::unique_ptr<Airframe> airframe;
  FlightModel flight;
};
JobFlight ResolveJobFlight(const RunContext& context, const Job& job);

/// Runs `job` here, in the calling thread; `progress` (if set) is called with k + 1 after each
/// step k. Throws like Fly, and std::invalid_argument for a job `context` cannot run (an index
/// out of range, more steps than the fire history holds, rigid body without an airframe).
RunResult RunJob(const RunContext& context, const Job& job, const std::function<void(int)>& progress = {});

/// What RunBatch throws when its `stop` flag was raised: jobs not started were skipped, running
/// ones stopped at their next step.
class BatchStopped : public std::runtime_error {
 public:
  BatchStopped() : std::runtime_error("the batch was stopped") {}
};

/// Runs every job of `batch` on `executor`; result i belongs to job i. A job that stops with
/// core::RunError comes back with RunResult::failure set, and the batch goes on; any other
/// error throws exec::JobError naming the job's index, scenario and fleet size. With `stop`
/// (which another thread may raise), a raised flag ends the batch with BatchStopped.
std::vector<RunResult> RunBatch(const RunContext& context, const Batch& batch, exec::Executor& executor,
                                const exec::ProgressFunction& progress = {}, const std::atomic<bool>* stop = nullptr);

/// FC and RE averaged over a set of scenarios (paper Algorithm 2, lines 12-16).
struct MeanObjectives {
  double coverage = 0.0;          // mean coverage_final
  double energy_remaining = 0.0;  // mean energy_remaining; rigid body: mean energy_remaining_uncrashed
  int failed_runs = 0;            // runs that stopped with a RunError: counted as FC = RE = 0
  int crashed = 0;                // crashed UAVs, summed over the runs
};

/// The mean objectives of each gains set over every scenario of `context`, flown as `base`
/// says (its scenario and gains are replaced; kinematic and idealised by default): one batch
/// of gains x scenarios jobs, summed in scenario order. Under rigid-body dynamics the energy
/// objective counts a crashed UAV's unspent energy as spent (energy_remaining_uncrashed):
/// a rigid body that crashes draws nothing more, and without this a crash saves energy
/// (docs/optimizer.md, "Crashes in the energy objective"). Kinematic UAVs crash only when
/// their energy runs out, so there the two are the same bits in every shipped experiment.
std::vector<MeanObjectives> EvaluateMeans(const RunContext& context, const std::vector<core::Gains>& gains,
                                          exec::Executor& executor, const Job& base = {});

/// Decision vectors -> objective vectors, by index (an optimizer's batch fitness).
using ObjectivesBatch = std::function<std::vector<std::vector<double>>(const std::vector<std::vector<double>>&)>;

/// evolve's fitness: each decision vector (the 20 genes, c1..c10, e1..e10) flown on every
/// scenario of `context` as EvaluateMeans does, minimised as (-FC, -RE). Both `context` and
/// `executor` must outlive the function.
ObjectivesBatch MeanObjectivesFitness(const RunContext& context, exec::Executor& executor, const Job& base = {});

}  // namespace firetrack::sim
