// firetrack.simulate and firetrack.run_batch (docs/python.md, "Runs and batches"): the
// command line's simulate without its files, and a batch of such runs on the executor.

#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>

#include "bindings/common.hpp"
#include "bindings/parts.hpp"
#include "core/error.hpp"
#include "config/embedded_models.hpp"
#include "output/metrics_json.hpp"
#include "sim/batch.hpp"

namespace firetrack::python {

namespace {

RunArguments ArgumentsOf(const py::dict& job) {
  RunArguments a;
  for (const auto& [key, value] : job) {
    const std::string k = py::str(key).cast<std::string>();
    try {
      if (k == "scenario") a.scenario = value.cast<std::string>();
      else if (k == "gains") a.gains = value.cast<std::string>();
      else if (k == "uavs") a.uavs = value.cast<int>();
      else if (k == "steps") a.steps = value.cast<int>();
      else if (k == "dynamics") a.dynamics = value.cast<std::string>();
      else if (k == "energy") a.energy = value.cast<std::optional<std::string>>();
      else if (k == "airframe") a.airframe = value.cast<std::optional<std::string>>();
      else if (k == "physics_hz") a.physics_hz = value.cast<std::optional<double>>();
      else if (k == "field_mode") a.field_mode = value.cast<std::optional<std::string>>();
      else if (k == "replicate") a.replicate = value.cast<int>();
      else if (k != "overrides" && k != "trajectory") ThrowInputError(k, "no such argument of a run");
    } catch (const py::cast_error&) {
      ThrowInputError(k, "the wrong type: " + py::repr(value).cast<std::string>());
    }
  }
  if (a.gains.empty()) ThrowInputError("gains", "a run needs gains (a name or a path)");
  return a;
}

// One run's Python result: its metrics.json text and, when kept, trajectory.csv's columns.
py::dict ResultOf(sim::RunResult& r, const sim::Job& job, const sim::RunContext& context, const std::string& gains,
                  double fire_history_s, const std::string& fire_digest) {
  py::dict out;
  out["failure"] = r.failure;
  out["metrics_json"] = output::MetricsJson(r.metrics, job.gains, {gains, fire_history_s, fire_digest});
  const double dt_s = context.scenario(job.scenario).dt_s;
  out["trajectory"] = job.record.trajectory && r.failure.empty() ? py::object(TrajectoryArrays(std::move(r.trajectory), dt_s)) : py::none();
  return out;
}

// The prepared runs on `threads` threads without the GIL (Ctrl-C stops them), as Python
// results; `sets` (if given) labels each with its evaluation set.
py::list RunPrepared(const workflow::PreparedBatch& batch, const std::vector<std::string>& gains, unsigned threads,
                     const py::object& progress, const std::vector<std::string>* sets = nullptr) {
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> done{0};
  std::vector<sim::RunResult> results;
  RunReleased(
      [&] {
        results = workflow::RunPreparedBatch(batch, threads, [&](std::size_t d, std::size_t) { done.store(d); }, &stop);
      },
      stop, ProgressTick(progress, done, batch.jobs.size()));
  py::list out;
  for (std::size_t i = 0; i < results.size(); ++i) {
    py::dict d = ResultOf(results[i], batch.jobs[i], batch.context, gains[i], batch.fire_history_s[i], batch.fire_digest[i]);
    if (sets != nullptr) d["set"] = (*sets)[i];
    out.append(d);
  }
  return out;
}

py::dict Simulate(const RunArguments& args, const py::object& overrides, bool trajectory, const py::object& progress) {
  workflow::RunSpec spec{args.Request(), SettingsOf(overrides), trajectory};
  if (args.gains.empty()) ThrowInputError("gains", "a run needs gains (a name or a path)");
  const workflow::PreparedBatch batch = workflow::PrepareBatch({&spec, 1});
  sim::Job job = batch.jobs.front();
  const int steps = sim::JobScenario(batch.context, job).steps;
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> step{0};
  sim::RunResult result;
  RunReleased(
      [&] {
        result = sim::RunJob(batch.context, job, [&](int k) {
          step.store(static_cast<std::size_t>(k), std::memory_order_relaxed);
          if (stop.load(std::memory_order_relaxed)) throw sim::BatchStopped();
        });
      },
      stop, ProgressTick(progress, step, static_cast<std::size_t>(steps)));
  return ResultOf(result, job, batch.context, args.gains, batch.fire_history_s.front(), batch.fire_digest.front());
}

py::list RunBatch(const py::list& jobs, unsigned threads, const py::object& progress) {
  std::vector<workflow::RunSpec> specs;
  std::vector<std::string> gains;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (!py::isinstance<py::dict>(jobs[i])) ThrowInputError("jobs", "job " + std::to_string(i) + " is no dict of simulate's arguments");
    const py::dict job = jobs[i].cast<py::dict>();
    RunArguments a;
    try {
      a = ArgumentsOf(job);
    } catch (const core::InputError& e) {
      throw core::InputError(e.file(), e.line(), e.key(), "run " + std::to_string(i) + ": " + e.message());
    }
    const py::object overrides = job.contains("overrides") ? py::object(job["overrides"]) : py::object(py::none());
    const bool trajectory = job.contains("trajectory") ? job["trajectory"].cast<bool>() : false;
    specs.push_back({a.Request(), SettingsOf(overrides), trajectory});
    gains.push_back(a.gains);
  }
  return RunPrepared(workflow::PrepareBatch(specs), gains, threads, progress);
}

py::list Evaluate(const std::string& gains, const std::vector<std::string>& scenarios, const std::string& experiment,
                  int uavs, int steps, const std::string& boundary_target, const RunArguments& flight,
                  const py::object& overrides, unsigned threads, const py::object& progress) {
  workflow::EvaluateRequest r;
  r.gains = gains;
  r.scenarios = scenarios;
  r.experiment = experiment;
  r.uavs = uavs;
  r.steps = steps;
  r.boundary_target = boundary_target;
  r.flight = flight.Flight();
  if (!boundary_target.empty() && boundary_target != "nearest" && boundary_target != "centroid") {
    ThrowInputError("boundary_target", "expected nearest or centroid, got '" + boundary_target + "'");
  }
  std::vector<std::string> sets;
  const workflow::PreparedBatch batch = workflow::PrepareEvaluation(r, SettingsOf(overrides), sets);
  return RunPrepared(batch, std::vector<std::string>(batch.jobs.size(), gains), threads, progress, &sets);
}

std::string ModelText(const std::string& kind, const std::string& name_or_path) {
  if (const config::EmbeddedModel* m = config::FindEmbeddedModel("models/" + kind + "/" + name_or_path + ".yaml")) {
    return std::string(m->text);
  }
  std::ifstream in(name_or_path, std::ios::binary);
  if (!in) {
    std::string known;
    for (const std::string& n : config::EmbeddedNames("models/" + kind)) known += (known.empty() ? "" : ", ") + n;
    throw core::InputError(name_or_path, 0, "", "no such file, and no shipped " + kind + " of that name (" + known + ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

void BindRuns(py::module_& m) {
  m.def(
      "_evaluate",
      [](const std::string& gains, const std::vector<std::string>& scenarios, const std::string& experiment, int uavs,
         int steps, const std::string& boundary_target, const std::string& dynamics, std::optional<std::string> energy,
         std::optional<std::string> airframe, std::optional<double> physics_hz, const py::object& overrides,
         unsigned threads, const py::object& progress) {
        RunArguments a{"", gains, 0, 0, dynamics, energy, airframe, physics_hz, std::nullopt, 0};
        return Evaluate(gains, scenarios, experiment, uavs, steps, boundary_target, a, overrides, threads, progress);
      },
      py::arg("gains"), py::arg("scenarios"), py::arg("experiment"), py::arg("uavs"), py::arg("steps"),
      py::arg("boundary_target"), py::arg("dynamics"), py::arg("energy"), py::arg("airframe"), py::arg("physics_hz"),
      py::arg("overrides"), py::arg("threads"), py::arg("progress"));
  m.def("_model_text", &ModelText, py::arg("kind"), py::arg("name_or_path"));
  m.def(
      "_simulate",
      [](const std::string& scenario, const std::string& gains, int uavs, int steps, const std::string& dynamics,
         std::optional<std::string> energy, std::optional<std::string> airframe, std::optional<double> physics_hz,
         std::optional<std::string> field_mode, int replicate, const py::object& overrides, bool trajectory,
         const py::object& progress) {
        RunArguments a{scenario, gains, uavs, steps, dynamics, energy, airframe, physics_hz, field_mode, replicate};
        return Simulate(a, overrides, trajectory, progress);
      },
      py::arg("scenario"), py::arg("gains"), py::arg("uavs") = 0, py::arg("steps") = 0,
      py::arg("dynamics") = "kinematic", py::arg("energy") = py::none(), py::arg("airframe") = py::none(),
      py::arg("physics_hz") = py::none(), py::arg("field_mode") = py::none(), py::arg("replicate") = 0,
      py::arg("overrides") = py::none(), py::arg("trajectory") = true, py::arg("progress") = py::none());
  m.def("_run_batch", &RunBatch, py::arg("jobs"), py::arg("threads") = 0, py::arg("progress") = py::none());
}

}  // namespace firetrack::python
