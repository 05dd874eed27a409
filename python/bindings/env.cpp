// firetrack.Env and firetrack.VectorEnv (docs/python.md, "The environment"): env::Environment
// and env::VectorEnvironment over a scenario read as simulate reads it.

#include <chrono>
#include <map>
#include <memory>

#include "bindings/common.hpp"
#include "bindings/parts.hpp"
#include "config/config_reader.hpp"
#include "control/potential_field.hpp"
#include "core/error.hpp"
#include "env/environment.hpp"
#include "env/vector_environment.hpp"
#include "output/metrics_json.hpp"
#include "sim/batch.hpp"

namespace firetrack::python {

namespace {

// What an environment flies: the scenario's context (its fire history), the job's flight, and
// the potential fields field_action has built, by the gains' name.
struct EnvSetup {
  EnvSetup(const RunArguments& args, const py::object& overrides) : gains_name(args.gains) {
    workflow::RunSpec spec{args.Request(), SettingsOf(overrides), false};
    batch = workflow::PrepareBatch({&spec, 1});
    job = batch.jobs.front();
    flight = std::make_unique<sim::JobFlight>(sim::ResolveJobFlight(batch.context, job));
    fire_history_s = batch.fire_history_s.front();
    fire_digest = batch.fire_digest.front();
  }

  const control::PotentialField& Field(const py::object& gains) {
    if (gains.is_none() && own_field != nullptr) return *own_field;
    std::string name;
    if (gains.is_none()) {
      if (gains_name.empty()) ThrowInputError("gains", "the environment has no gains of its own: name some");
      name = gains_name;
    } else if (py::isinstance<py::str>(gains)) {
      name = gains.cast<std::string>();
    } else {
      ThrowInputError("gains", "expected a gains file's name or path");
    }
    auto it = fields.find(name);
    if (it == fields.end()) {
      const core::Gains g = name == gains_name ? job.gains : config::ReadGains(name);
      it = fields.emplace(name, std::make_unique<control::PotentialField>(flight->scenario.control, g)).first;
    }
    if (name == gains_name) own_field = it->second.get();
    return *it->second;
  }

  const fire::FireHistory& history() const { return batch.context.history(job.scenario); }

  std::string gains_name;
  workflow::PreparedBatch batch;
  sim::Job job;
  std::unique_ptr<sim::JobFlight> flight;
  double fire_history_s = 0.0;
  std::string fire_digest;  // fire::FireDigest of history(), for metrics.json
  std::map<std::string, std::unique_ptr<control::PotentialField>> fields;
  const control::PotentialField* own_field = nullptr;  // the environment's gains' field, once built
};

// (N, 3) float64 C-contiguous view of an action, or firetrack.InputError.
py::array_t<double, py::array::c_style | py::array::forcecast> ActionArray(const py::object& action, int rows,
                                                                          const char* what) {
  auto a = AsDoubleArray(action);
  if (!a) ThrowInputError(what, "expected an array of numbers");
  if (a.ndim() != 2 || a.shape(0) != rows || a.shape(1) != 3) {
    std::string shape = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(a.shape(d));
    ThrowInputError(what, "expected shape (" + std::to_string(rows) + ", 3), got " + shape + ")");
  }
  return a;
}

class PyEnv {
 public:
  PyEnv(const RunArguments& args, const py::object& overrides, const env::EnvOptions& options)
      : setup_(std::make_unique<EnvSetup>(args, overrides)),
        env_(std::make_unique<env::Environment>(setup_->flight->scenario, setup_->history(), setup_->flight->flight,
                                                options)) {}

  py::tuple Reset(const py::object& seed, const py::object& options) {
    RequireOpen();
    if (!options.is_none() && !py::isinstance<py::dict>(options)) ThrowInputError("options", "expected a dict or None");
    if (!options.is_none() && py::len(options) > 0) ThrowInputError("options", "no reset options are known");
    if (seed.is_none()) {
      next_replicate_ = started_ ? next_replicate_ + 1 : 0;
    } else {
      if (py::isinstance<py::bool_>(seed) || !py::isinstance<py::int_>(seed)) ThrowInputError("seed", "expected an int >= 0 or None");
      const long long s = seed.cast<long long>();
      if (s < 0 || s > workflow::kWindMaxReplicate) {
        ThrowInputError("seed", "expected 0 .. " + std::to_string(workflow::kWindMaxReplicate) + " (the replicate)");
      }
      next_replicate_ = static_cast<int>(s);
    }
    env_->Reset(next_replicate_);
    trajectory_ = py::object();
    started_ = true;
    step_seconds_ = 0.0;
    py::dict info;
    info["replicate"] = next_replicate_;
    info["step"] = 0;
    return py::make_tuple(Observation(), info);
  }

  py::tuple Step(const py::object& action) {
    RequireStarted();
    if (env_->done()) throw std::logic_error("step: the episode has ended; call reset()");
    const auto a = ActionArray(action, env_->uav_count(), "action");
    env::StepOutcome o;
    const auto start = std::chrono::steady_clock::now();
    try {
      o = env_->Step({a.data(), static_cast<std::size_t>(a.size())});
    } catch (const std::invalid_argument& e) {
      ThrowInputError("action", e.what());
    }
    step_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // The info dict and the tuple through the C API, with keys made once: a step's Python
    // cost is part of what the benchmark holds to 10 % of the step (docs/python.md).
    static PyObject* const kCoverage = PyUnicode_InternFromString("coverage");
    static PyObject* const kEnergy = PyUnicode_InternFromString("energy_spent_j");
    static PyObject* const kCrashes = PyUnicode_InternFromString("new_crashes");
    static PyObject* const kStep = PyUnicode_InternFromString("step");
    py::object obs = Observation();
    PyObject* info = PyDict_New();
    SetItem(info, kCoverage, PyFloat_FromDouble(o.coverage));
    SetItem(info, kEnergy, PyFloat_FromDouble(o.energy_spent_j));
    SetItem(info, kCrashes, PyLong_FromLong(o.new_crashes));
    SetItem(info, kStep, PyLong_FromLong(env_->step()));
    PyObject* out = PyTuple_New(5);
    if (info == nullptr || out == nullptr) throw py::error_already_set();
    PyTuple_SET_ITEM(out, 0, obs.release().ptr());
    PyTuple_SET_ITEM(out, 1, PyFloat_FromDouble(o.reward));
    PyTuple_SET_ITEM(out, 2, py::bool_(o.terminated).release().ptr());
    PyTuple_SET_ITEM(out, 3, py::bool_(o.truncated).release().ptr());
    PyTuple_SET_ITEM(out, 4, info);
    return py::reinterpret_steal<py::tuple>(out);
  }

  py::array_t<double> FieldAction(const py::object& gains) {
    RequireStarted();
    py::array_t<double> out = NewArray(env_->uav_count(), 3);
    env_->FieldCommands(setup_->Field(gains), {out.mutable_data(), static_cast<std::size_t>(out.size())});
    return out;
  }

  py::array_t<double> Saturate(const py::object& action) {
    RequireStarted();
    const auto a = ActionArray(action, env_->uav_count(), "action");
    py::array_t<double> out = NewArray(env_->uav_count(), 3);
    env_->Saturate({a.data(), static_cast<std::size_t>(a.size())}, {out.mutable_data(), static_cast<std::size_t>(out.size())});
    return out;
  }

  // The rest of the episode with `gains`'s field, each step as a Python loop of field_action,
  // step and its observation would do it, without Python: the benchmark's C++ loop (and a
  // fast-forward). Returns the steps flown.
  int FlyField(const py::object& gains) {
    RequireStarted();
    const control::PotentialField& field = setup_->Field(gains);
    const std::size_t n = static_cast<std::size_t>(env_->uav_count());
    std::vector<double> command(n * 3), obs(n * static_cast<std::size_t>(env_->layout().row_size()));
    int steps = 0;
    py::gil_scoped_release release;
    const auto start = std::chrono::steady_clock::now();
    while (!env_->done()) {
      env_->FieldCommands(field, command);
      env_->Step(command);
      env_->Observe(obs);
      ++steps;
    }
    step_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return steps;
  }

  std::string MetricsJson() {
    RequireStarted();
    sim::RunMetrics m = env_->Metrics();
    m.wall_time_s = step_seconds_;
    return output::MetricsJson(m, setup_->job.gains, {setup_->gains_name, setup_->fire_history_s, setup_->fire_digest});
  }

  py::object Trajectory() {
    RequireStarted();
    if (!env_->done()) throw std::logic_error("trajectory: the episode has not ended");
    // Made once per episode: env::Environment::Result moves the recordings out.
    if (!trajectory_) trajectory_ = TrajectoryArrays(std::move(env_->Result().trajectory), setup_->flight->scenario.dt_s);
    return trajectory_;
  }

  void Close() {
    env_.reset();
    setup_.reset();
  }

  const env::Environment& env() const {
    RequireOpen();
    return *env_;
  }
  bool closed() const { return env_ == nullptr; }

 private:
  void RequireOpen() const {
    if (!env_) throw std::logic_error("the environment is closed");
  }
  void RequireStarted() const {
    RequireOpen();
    if (!started_) throw std::logic_error("call reset() first");
  }
  // dict[key] = value, stealing the new reference `value`.
  static void SetItem(PyObject* dict, PyObject* key, PyObject* value) {
    if (dict == nullptr || value == nullptr || PyDict_SetItem(dict, key, value) != 0) {
      Py_XDECREF(value);
      throw py::error_already_set();
    }
    Py_DECREF(value);
  }


  py::array_t<double> Observation() {
    py::array_t<double> obs = NewArray(env_->uav_count(), env_->layout().row_size());
    env_->Observe({obs.mutable_data(), static_cast<std::size_t>(obs.size())});
    return obs;
  }

  std::unique_ptr<EnvSetup> setup_;
  std::unique_ptr<env::Environment> env_;
  py::object trajectory_;  // the episode's trajectory arrays, once made
  int next_replicate_ = 0;
  bool started_ = false;
  double step_seconds_ = 0.0;
};

class PyVectorEnv {
 public:
  PyVectorEnv(const RunArguments& args, const py::object& overrides, const env::EnvOptions& options, int count,
              unsigned threads)
      : setup_(std::make_unique<EnvSetup>(args, overrides)),
        envs_(std::make_unique<env::VectorEnvironment>(setup_->flight->scenario, setup_->history(),
                                                       setup_->flight->flight, count, threads, options)) {
    const int n = envs_->uav_count();
    obs_ = py::array_t<double>({count, n, envs_->layout().row_size()});
    rewards_ = py::array_t<double>(count);
    terminated_ = py::array_t<bool>(count);
    truncated_ = py::array_t<bool>(count);
    commands_ = py::array_t<double>({count, n, 3});
  }

  py::tuple Reset(const py::object& seed) {
    RequireOpen();
    int first = 0;
    if (!seed.is_none()) {
      if (py::isinstance<py::bool_>(seed) || !py::isinstance<py::int_>(seed)) ThrowInputError("seed", "expected an int >= 0 or None");
      const long long s = seed.cast<long long>();
      if (s < 0 || s > workflow::kWindMaxReplicate) ThrowInputError("seed", "expected 0 .. " + std::to_string(workflow::kWindMaxReplicate));
      first = static_cast<int>(s);
    } else if (started_) {
      first = envs_->next_unused_replicate();
    }
    {
      const std::span<double> obs = Span(obs_);
      py::gil_scoped_release release;
      envs_->Reset(first, obs);
    }
    started_ = true;
    return py::make_tuple(obs_, py::dict());
  }

  py::tuple Step(const py::object& actions) {
    RequireOpen();
    if (!started_) throw std::logic_error("call reset() first");
    const int k = envs_->count(), n = envs_->uav_count();
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(actions);
    if (!a || a.ndim() != 3 || a.shape(0) != k || a.shape(1) != n || a.shape(2) != 3) {
      ThrowInputError("actions", "expected shape (" + std::to_string(k) + ", " + std::to_string(n) + ", 3)");
    }
    std::vector<std::uint8_t> term(static_cast<std::size_t>(k)), trunc(static_cast<std::size_t>(k));
    const std::span<double> obs = Span(obs_), rewards = Span(rewards_);
    try {
      py::gil_scoped_release release;
      envs_->Step({a.data(), static_cast<std::size_t>(a.size())}, obs, rewards, term, trunc);
    } catch (const std::invalid_argument& e) {
      ThrowInputError("actions", e.what());
    }
    bool* t = terminated_.mutable_data();
    bool* u = truncated_.mutable_data();
    for (int i = 0; i < k; ++i) {
      t[i] = term[static_cast<std::size_t>(i)] != 0;
      u[i] = trunc[static_cast<std::size_t>(i)] != 0;
    }
    return py::make_tuple(obs_, rewards_, terminated_, truncated_, py::dict());
  }

  py::array_t<double> FieldActions(const py::object& gains) {
    RequireOpen();
    if (!started_) throw std::logic_error("call reset() first");
    const control::PotentialField& field = setup_->Field(gains);
    {
      const std::span<double> commands = Span(commands_);
      py::gil_scoped_release release;
      envs_->FieldCommands(field, commands);
    }
    return commands_;
  }

  // `steps` steps of every environment with `gains`'s field, as a Python loop of
  // field_actions and step would do them (the benchmark's C++ loop).
  void FlyField(const py::object& gains, int steps) {
    RequireOpen();
    if (!started_) throw std::logic_error("call reset() first");
    const control::PotentialField& field = setup_->Field(gains);
    const std::size_t k = static_cast<std::size_t>(envs_->count());
    std::vector<std::uint8_t> term(k), trunc(k);
    const std::span<double> commands = Span(commands_), obs = Span(obs_), rewards = Span(rewards_);
    py::gil_scoped_release release;
    for (int s = 0; s < steps; ++s) {
      envs_->FieldCommands(field, commands);
      envs_->Step(commands, obs, rewards, term, trunc);
    }
  }

  std::string MetricsJson(int k) {
    RequireOpen();
    if (k < 0 || k >= envs_->count()) throw py::index_error("no environment " + std::to_string(k));
    return output::MetricsJson(envs_->at(k).Metrics(), setup_->job.gains, {setup_->gains_name, setup_->fire_history_s, setup_->fire_digest});
  }

  void Close() {
    envs_.reset();
    setup_.reset();
  }
  const env::VectorEnvironment& envs() const {
    RequireOpen();
    return *envs_;
  }
  const sim::Scenario& scenario() const {
    RequireOpen();
    return setup_->flight->scenario;
  }

 private:
  template <typename T>
  static std::span<T> Span(py::array_t<T>& a) {
    return {a.mutable_data(), static_cast<std::size_t>(a.size())};
  }
  void RequireOpen() const {
    if (!envs_) throw std::logic_error("the environment is closed");
  }

  std::unique_ptr<EnvSetup> setup_;
  std::unique_ptr<env::VectorEnvironment> envs_;
  py::array_t<double> obs_, rewards_, commands_;
  py::array_t<bool> terminated_, truncated_;
  bool started_ = false;
};

env::EnvOptions OptionsOf(int neighbours, double energy_weight, double crash_penalty, bool record) {
  if (neighbours < 0 || neighbours > 1000) ThrowInputError("neighbours", "expected 0 .. 1000");
  if (!std::isfinite(energy_weight)) ThrowInputError("energy_weight", "expected a finite number");
  if (!std::isfinite(crash_penalty)) ThrowInputError("crash_penalty", "expected a finite number");
  return {.neighbour_slots = neighbours, .reward = {energy_weight, crash_penalty}, .record_trajectory = record};
}

py::dict LayoutOf(const env::ObservationLayout& l) {
  using L = env::ObservationLayout;
  py::dict d;
  d["position"] = py::slice(L::kPosition, L::kPosition + 3, 1);
  d["velocity"] = py::slice(L::kVelocity, L::kVelocity + 3, 1);
  d["energy"] = L::kEnergy;
  d["live"] = L::kLive;
  d["tilt"] = L::kTilt;
  d["target_count"] = L::kTargetCount;
  d["neighbour_count"] = L::kNeighbourCount;
  d["targets"] = py::slice(l.first_target(), l.first_neighbour(), 1);
  d["neighbours"] = py::slice(l.first_neighbour(), l.row_size(), 1);
  d["target_slots"] = l.target_slots;
  d["neighbour_slots"] = l.neighbour_slots;
  d["row_size"] = l.row_size();
  return d;
}

py::dict LimitsOf(const sim::Scenario& s) {
  py::dict d;
  d["max_speed_mps"] = s.control.max_speed_mps;
  d["max_climb_rate_mps"] = s.control.max_climb_rate_mps;
  d["dt_s"] = s.dt_s;
  d["steps"] = s.steps;
  d["uav_count"] = s.fleet.uav_count;
  d["aoi_m"] = py::make_tuple(s.aoi.size_x_m, s.aoi.size_y_m);
  d["altitude_band_m"] = py::make_tuple(s.control.min_altitude_m, s.control.max_altitude_m);
  return d;
}

}  // namespace

namespace {

void BindSingleEnv(py::module_& m) {
  py::class_<PyEnv>(m, "_Env")
      .def(py::init([](const std::string& scenario, std::optional<std::string> gains, int uavs, int steps,
                       const std::string& dynamics, std::optional<std::string> energy, std::optional<std::string> airframe,
                       std::optional<double> physics_hz, std::optional<std::string> field_mode, const py::object& overrides,
                       int neighbours, double energy_weight, double crash_penalty, bool record_trajectory) {
             RunArguments a{scenario, gains.value_or(""), uavs, steps, dynamics, energy, airframe, physics_hz, field_mode, 0};
             return std::make_unique<PyEnv>(a, overrides, OptionsOf(neighbours, energy_weight, crash_penalty, record_trajectory));
           }),
           py::arg("scenario"), py::arg("gains") = py::none(), py::arg("uavs") = 0, py::arg("steps") = 0,
           py::arg("dynamics") = "kinematic", py::arg("energy") = py::none(), py::arg("airframe") = py::none(),
           py::arg("physics_hz") = py::none(), py::arg("field_mode") = py::none(), py::arg("overrides") = py::none(),
           py::arg("neighbours") = 4, py::arg("energy_weight") = 0.0, py::arg("crash_penalty") = 0.0,
           py::arg("record_trajectory") = false)
      .def("reset", &PyEnv::Reset, py::kw_only(), py::arg("seed") = py::none(), py::arg("options") = py::none())
      .def("step", &PyEnv::Step, py::arg("action"))
      .def("field_action", &PyEnv::FieldAction, py::arg("gains") = py::none())
      .def("saturate", &PyEnv::Saturate, py::arg("action"))
      .def("_metrics_json", &PyEnv::MetricsJson)
      .def("_fly_field", &PyEnv::FlyField, py::arg("gains") = py::none())
      .def("trajectory", &PyEnv::Trajectory)
      .def("close", &PyEnv::Close)
      .def_property_readonly("closed", &PyEnv::closed)
      .def_property_readonly("_layout", [](const PyEnv& e) { return LayoutOf(e.env().layout()); })
      .def_property_readonly("_limits", [](const PyEnv& e) { return LimitsOf(e.env().scenario()); })
      .def_property_readonly("num_uavs", [](const PyEnv& e) { return e.env().uav_count(); })
      .def_property_readonly("step_index", [](const PyEnv& e) { return e.env().step(); });
}

void BindVectorEnv(py::module_& m) {
  py::class_<PyVectorEnv>(m, "_VectorEnv")
      .def(py::init([](const std::string& scenario, int num_envs, unsigned threads, std::optional<std::string> gains,
                       int uavs, int steps, const std::string& dynamics, std::optional<std::string> energy,
                       std::optional<std::string> airframe, std::optional<double> physics_hz,
                       std::optional<std::string> field_mode, const py::object& overrides, int neighbours,
                       double energy_weight, double crash_penalty) {
             RunArguments a{scenario, gains.value_or(""), uavs, steps, dynamics, energy, airframe, physics_hz, field_mode, 0};
             return std::make_unique<PyVectorEnv>(a, overrides, OptionsOf(neighbours, energy_weight, crash_penalty, false),
                                                  num_envs, threads);
           }),
           py::arg("scenario"), py::arg("num_envs"), py::arg("threads") = 0, py::arg("gains") = py::none(),
           py::arg("uavs") = 0, py::arg("steps") = 0, py::arg("dynamics") = "kinematic", py::arg("energy") = py::none(),
           py::arg("airframe") = py::none(), py::arg("physics_hz") = py::none(), py::arg("field_mode") = py::none(),
           py::arg("overrides") = py::none(), py::arg("neighbours") = 4, py::arg("energy_weight") = 0.0,
           py::arg("crash_penalty") = 0.0)
      .def("reset", &PyVectorEnv::Reset, py::kw_only(), py::arg("seed") = py::none())
      .def("step", &PyVectorEnv::Step, py::arg("actions"))
      .def("field_actions", &PyVectorEnv::FieldActions, py::arg("gains") = py::none())
      .def("_metrics_json", &PyVectorEnv::MetricsJson, py::arg("index"))
      .def("_fly_field", &PyVectorEnv::FlyField, py::arg("gains") = py::none(), py::arg("steps") = 1)
      .def("close", &PyVectorEnv::Close)
      .def_property_readonly("_layout", [](const PyVectorEnv& e) { return LayoutOf(e.envs().layout()); })
      .def_property_readonly("_limits", [](const PyVectorEnv& e) { return LimitsOf(e.scenario()); })
      .def_property_readonly("num_envs", [](const PyVectorEnv& e) { return e.envs().count(); })
      .def_property_readonly("num_uavs", [](const PyVectorEnv& e) { return e.envs().uav_count(); });
}

}  // namespace

void BindEnv(py::module_& m) {
  BindSingleEnv(m);
  BindVectorEnv(m);
}

}  // namespace firetrack::python
