#pragma once
// Runs resolved for a library caller (Python's firetrack.simulate and run_batch, docs/python.md):
// what `firetrack simulate` reads and checks, plus settings of parameter paths, and the
// batch of such runs through the executor `evaluate` uses. Simulate reads its inputs with
// ReadRun too, so the command line and Python fly the same jobs.

#include <atomic>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "sim/batch.hpp"
#include "sim/job.hpp"
#include "sim/run_context.hpp"
#include "sim/scenario.hpp"
#include "workflow/requests.hpp"

namespace firetrack::workflow {

/// A parameter path set to a value (docs/python.md, "Overrides"): a scenario key by its path
/// ("fleet.uav_count", or "scenario.fleet.uav_count"), an airframe key behind "airframe."
/// ("airframe.body.dry_mass_kg", rigid body only), a gene ("gains.c3"). The value is a number
/// in the key's unit, or for a choice key (control.field_mode) one of its names.
struct Setting {
  std::string path;
  double number = 0.0;
  std::string name;  // non-empty: a choice's name instead of `number`
};

/// The source label of settings in error messages ("overrides").
inline constexpr const char* kSettingsSource = "overrides";

/// One run as `simulate` resolves it: its scenario (options and settings applied, checked)
/// and its job; airframes are read into `context` (its fire history is not built yet).
struct ResolvedRun {
  sim::Scenario scenario;
  sim::Job job;
};

/// Reads `request`'s scenario and gains (empty: all zero, for an environment whose policy is
/// outside; the command line always names gains), its uavs, steps, replicate and flight options, then
/// applies `settings` in order, then checks the result. Throws core::InputError naming the
/// file, line and key, or for a setting kSettingsSource and its path, before any work.
ResolvedRun ReadRun(const SimulateRequest& request, std::span<const Setting> settings, sim::RunContext& context);

/// One run of `evaluate`, and the experiment's set its scenario is in ("train", "test", or ""
/// for --scenarios).
struct EvaluationRun {
  ResolvedRun run;
  std::string set;
};

/// The runs `evaluate` flies for `request`: its gains on each scenario it names, or on an
/// experiment's train and test scenarios (the experiment's fleet size and steps), with its
/// uavs, steps, boundary target and flight options, then `settings` applied (as ReadRun's),
/// each checked. Throws core::InputError before any work, naming the file and key; for
/// neither or both of scenarios and experiment, the key "--scenarios".
std::vector<EvaluationRun> ReadEvaluation(const EvaluateRequest& request, std::span<const Setting> settings,
                                          sim::RunContext& context);

/// A batch of runs resolved: one context (each run's scenario and fire history) and a job per run.
struct PreparedBatch {
  sim::RunContext context;
  sim::Batch jobs;
  std::vector<double> fire_history_s;  // per run: its fire history's wall time [s]
  std::vector<std::string> fire_digest;  // per run: fire::FireDigest of its fire, for its metrics.json
};

/// One run of a batch: what simulate would fly, and whether its trajectory is kept.
struct RunSpec {
  SimulateRequest request;
  std::vector<Setting> settings;
  bool record_trajectory = true;
};

/// ReadRun for every spec (all inputs checked before any fire history is built), then the
/// fire histories. Throws core::InputError like ReadRun, its message prefixed by the run's
/// index when there are several.
PreparedBatch PrepareBatch(std::span<const RunSpec> specs);

/// ReadEvaluation's runs as a batch (their fire histories built), each run's set in `sets`.
PreparedBatch PrepareEvaluation(const EvaluateRequest& request, std::span<const Setting> settings,
                                std::vector<std::string>& sets);

/// Runs the batch on `threads` threads (0: one per core; under MPI, its ranks: MakeExecutor);
/// result i belongs to job i, each the bits of sim::RunJob whatever the thread count.
/// `progress` (if set) gets (done, total) after each run, on a worker thread. A raised `stop`
/// ends the batch with sim::BatchStopped.
std::vector<sim::RunResult> RunPreparedBatch(const PreparedBatch& batch, unsigned threads,
                                             const std::function<void(std::size_t, std::size_t)>& progress = {},
                                             const std::atomic<bool>* stop = nullptr);

}  // namespace firetrack::workflow
