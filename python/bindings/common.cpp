#include "bindings/common.hpp"

#include <chrono>
#include <future>
#include <thread>

#include "core/error.hpp"
#include "exec/executor.hpp"
#include "output/simulation_output.hpp"
#include "sim/batch.hpp"

namespace firetrack::python {

namespace {

PyObject* input_error_type = nullptr;
PyObject* run_error_type = nullptr;

void RaiseInputError(const core::InputError& e) {
  py::object type = py::reinterpret_borrow<py::object>(input_error_type);
  py::object error = type(e.what());
  error.attr("file") = e.file();
  error.attr("line") = e.line();
  error.attr("key") = e.key();
  error.attr("message") = e.message();
  PyErr_SetObject(input_error_type, error.ptr());
}

}  // namespace

void RegisterErrors(py::module_& m) {
  input_error_type = PyErr_NewExceptionWithDoc(
      "firetrack.InputError",
      "Bad input: a file, a key or an argument that firetrack refuses before any work (the command\n"
      "line's exit code 2). .file, .line (0 when unknown), .key and .message say where and why.",
      PyExc_ValueError, nullptr);
  run_error_type = PyErr_NewExceptionWithDoc(
      "firetrack.RunError", "A run that could not complete (the command line's exit code 1).", PyExc_RuntimeError,
      nullptr);
  m.add_object("InputError", py::handle(input_error_type));
  m.add_object("RunError", py::handle(run_error_type));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::InputError& e) {
      RaiseInputError(e);
    } catch (const core::RunError& e) {
      PyErr_SetString(run_error_type, e.what());
    } catch (const exec::JobError& e) {
      PyErr_SetString(run_error_type, e.what());
    }
  });
}

py::array_t<double> NewArray(py::ssize_t rows, py::ssize_t cols) {
  auto& api = py::detail::npy_api::get();
  Py_intptr_t dims[2] = {rows, cols};
  PyObject* a = api.PyArray_NewFromDescr_(api.PyArray_Type_, api.PyArray_DescrFromType_(py::detail::npy_api::NPY_DOUBLE_),
                                          2, dims, nullptr, nullptr, 0, nullptr);
  if (a == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::array_t<double>>(a);
}

py::array_t<double, py::array::c_style | py::array::forcecast> AsDoubleArray(const py::object& value) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  auto& api = py::detail::npy_api::get();
  // The common case, an ndarray that is already what is needed: no conversion call at all.
  if (api.PyArray_Check_(value.ptr())) {
    const auto a = py::reinterpret_borrow<py::array>(value);
    const py::dtype type = a.dtype();
    const bool native_double = type.num() == py::detail::npy_api::NPY_DOUBLE_ &&
                               (type.byteorder() == '=' || type.byteorder() == '|' ||
                                type.byteorder() == (py::detail::npy_format_descriptor<double>::dtype().byteorder()));
    if (native_double && (a.flags() & py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_) != 0) {
      return py::reinterpret_borrow<Array>(value);
    }
  }
  try {
    return Array::ensure(value);
  } catch (const py::error_already_set&) {
    return Array();
  }
}

void ThrowInputError(const std::string& key, const std::string& message) {
  throw core::InputError("", 0, key, message);
}

std::vector<workflow::Setting> SettingsOf(const py::object& overrides) {
  std::vector<workflow::Setting> settings;
  if (overrides.is_none()) return settings;
  if (!py::isinstance<py::dict>(overrides)) ThrowInputError("overrides", "expected a dict {path: value}");
  for (const auto& [key, value] : overrides.cast<py::dict>()) {
    if (!py::isinstance<py::str>(key)) ThrowInputError("overrides", "a key is no str: " + py::repr(key).cast<std::string>());
    workflow::Setting s;
    s.path = key.cast<std::string>();
    if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value) ||
                                              py::isinstance<py::str>(value) || PyNumber_Check(value.ptr()))) {
      throw core::InputError(workflow::kSettingsSource, 0, s.path,
                             "expected a number or a choice's name, got " + py::repr(value).cast<std::string>());
    }
    if (py::isinstance<py::str>(value)) {
      s.name = value.cast<std::string>();
      if (s.name.empty()) throw core::InputError(workflow::kSettingsSource, 0, s.path, "an empty name");
    } else {
      s.number = py::reinterpret_borrow<py::object>(value).cast<double>();
    }
    settings.push_back(std::move(s));
  }
  return settings;
}

workflow::FlightRequest RunArguments::Flight() const {
  workflow::FlightRequest f;
  f.dynamics = dynamics;
  f.energy = energy.value_or("");
  f.airframe = airframe.value_or("");
  f.physics_hz = physics_hz.value_or(0.0);
  f.field_mode = field_mode.value_or("");
  if (physics_hz && !(*physics_hz > 0.0)) ThrowInputError("physics_hz", "expected a rate > 0 [Hz] or None");
  return f;
}

workflow::SimulateRequest RunArguments::Request() const {
  workflow::SimulateRequest r;
  r.scenario = scenario;
  r.gains = gains;
  r.uavs = uavs;
  r.steps = steps;
  r.replicate = replicate;
  r.flight = Flight();
  if (scenario.empty()) ThrowInputError("scenario", "expected a scenario's name or path");
  return r;
}

py::dict TrajectoryArrays(std::vector<sim::TrajectorySample>&& samples, double dt_s) {
  // No copy: every column the run stores as a double is a strided view into the run's own
  // rows (kept alive by a capsule that owns them), step and uav are int32 views, and only
  // t_s and tilt_deg, which the CSV computes, are new arrays. Copying the 90,000 rows of a
  // 6000-step, 15-UAV run into new arrays cost 8-27 ms of page faults on this VM.
  using Samples = std::vector<sim::TrajectorySample>;
  auto* owned = new Samples(std::move(samples));
  const py::capsule base(owned, [](void* p) { delete static_cast<Samples*>(p); });
  const Samples& rows = *owned;
  const auto n = static_cast<py::ssize_t>(rows.size());
  const auto stride = static_cast<py::ssize_t>(sizeof(sim::TrajectorySample));
  static const sim::TrajectorySample kProbe{};
  const auto* origin = reinterpret_cast<const char*>(&kProbe);
  const auto offset = [origin](const void* field) { return reinterpret_cast<const char*>(field) - origin; };
  const auto view = [&](auto dtype_of, std::ptrdiff_t field_offset) -> py::object {
    using T = decltype(dtype_of);
    const char* first = rows.empty() ? nullptr : reinterpret_cast<const char*>(rows.data()) + field_offset;
    py::array_t<T> a({n}, {stride}, reinterpret_cast<const T*>(first), base);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;  // the run's record
    return a;
  };
  const auto computed = [&](auto value) -> py::object {
    py::array_t<double> a(n);
    double* d = a.mutable_data();
    for (py::ssize_t r = 0; r < n; ++r) d[r] = value(rows[static_cast<std::size_t>(r)]);
    return a;
  };
  const sim::TrajectorySample& p = kProbe;
  py::dict out;
  const auto& names = output::TrajectoryColumnNames();
  const auto put = [&](std::size_t column, py::object array) { out[py::str(std::string(names[column]))] = std::move(array); };
  put(0, view(std::int32_t{}, offset(&p.step)));
  put(1, computed([dt_s](const sim::TrajectorySample& t) { return output::TrajectoryRow(t, dt_s)[1]; }));
  put(2, view(std::int32_t{}, offset(&p.uav)));
  const core::Vec3* vectors[] = {&p.p_WB, &p.v_WB};
  for (int v = 0; v < 2; ++v) {
    for (int a = 0; a < 3; ++a) put(3 + 3 * v + a, view(double{}, offset(vectors[v]->data() + a)));
  }
  put(9, view(double{}, offset(&p.energy_j)));
  for (int a = 0; a < 3; ++a) put(10 + a, view(double{}, offset(p.v_sp_W.data() + a)));
  put(13, view(double{}, offset(&p.power_w)));
  put(14, view(double{}, offset(&p.soc)));
  put(15, view(double{}, offset(&p.voltage_v)));
  put(16, computed([dt_s](const sim::TrajectorySample& t) { return output::TrajectoryRow(t, dt_s)[16]; }));
  put(17, view(double{}, offset(&p.energy_idealised_j)));
  for (int a = 0; a < 3; ++a) put(18 + a, view(double{}, offset(p.wind_W.data() + a)));
  for (int a = 0; a < 3; ++a) put(21 + a, view(double{}, offset(p.v_shaped_W.data() + a)));
  return out;
}

std::function<void()> ProgressTick(const py::object& progress, const std::atomic<std::size_t>& done, std::size_t total) {
  if (progress.is_none()) return {};
  return [progress, &done, total, reported = std::size_t{0}]() mutable {
    const std::size_t d = done.load();
    if (d == reported) return;
    reported = d;
    progress(d, total);
  };
}

void RunReleased(const std::function<void()>& body, std::atomic<bool>& stop, const std::function<void()>& tick,
                 int poll_ms) {
  std::exception_ptr error, tick_error;
  bool interrupted = false;
  std::promise<void> finished;
  std::future<void> done = finished.get_future();
  std::thread worker([&] {
    try {
      body();
    } catch (...) {
      error = std::current_exception();
    }
    finished.set_value();
  });
  for (bool ready = false; !ready;) {
    {
      py::gil_scoped_release release;
      ready = done.wait_for(std::chrono::milliseconds(poll_ms)) == std::future_status::ready;
    }
    if (tick && !tick_error) {
      try {
        tick();
      } catch (...) {
        tick_error = std::current_exception();  // the callback's own error, raised once the worker stopped
        stop = true;
      }
    }
    if (!ready && !interrupted && !tick_error && PyErr_CheckSignals() != 0) {
      interrupted = true;  // the KeyboardInterrupt stays set; the worker stops at its next step
      stop = true;
    }
  }
  worker.join();
  if (tick_error) std::rethrow_exception(tick_error);
  if (interrupted) throw py::error_already_set();
  if (error) std::rethrow_exception(error);
}

}  // namespace firetrack::python
