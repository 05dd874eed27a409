#pragma once
// What the binding files share (docs/python.md): the module's exceptions, the conversion of
// Python's keyword arguments into workflow requests and settings, and of results into
// Python objects (metrics.json's text, trajectory.csv's columns as numpy arrays).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/simulation.hpp"
#include "workflow/requests.hpp"
#include "workflow/runs.hpp"

namespace firetrack::python {

namespace py = pybind11;

/// Registers firetrack.InputError (a ValueError with .file, .line, .key, .message) and
/// firetrack.RunError (a RuntimeError) and the translation of core::InputError,
/// core::RunError and exec::JobError into them.
void RegisterErrors(py::module_& m);

/// Raises firetrack.InputError for a Python caller's bad argument (`key` names it).
[[noreturn]] void ThrowInputError(const std::string& key, const std::string& message);

/// A new C-contiguous float64 array of rows x cols, uninitialised, straight through numpy's C
/// API: a step's observation and a field action are made every step, and pybind11's general
/// constructor costs several times numpy.empty's (docs/python.md, "Measured").
py::array_t<double> NewArray(py::ssize_t rows, py::ssize_t cols);

/// `value` as a C-contiguous float64 array (no copy when it is one already), or a null array.
py::array_t<double, py::array::c_style | py::array::forcecast> AsDoubleArray(const py::object& value);

/// The overrides dict ({path: number or choice name}) as settings, in the dict's order; None
/// is none. A key that is no str, or a value that is no number or str (bool included),
/// raises firetrack.InputError naming the key.
std::vector<workflow::Setting> SettingsOf(const py::object& overrides);

/// simulate's keyword arguments as the command line's request (None: the file's own value).
struct RunArguments {
  std::string scenario;
  std::string gains;
  int uavs = 0;
  int steps = 0;
  std::string dynamics = "kinematic";
  std::optional<std::string> energy;
  std::optional<std::string> airframe;
  std::optional<double> physics_hz;
  std::optional<std::string> field_mode;
  int replicate = 0;

  workflow::SimulateRequest Request() const;
  /// The flight options alone (evaluate's).
  workflow::FlightRequest Flight() const;
};

/// trajectory.csv's columns of the rows `samples` (steps x uavs, step-major), by the CSV's
/// column names: step and uav int32, the rest float64, each a read-only numpy array; all but
/// t_s and tilt_deg are views into the rows, which the arrays then own (no copy).
py::dict TrajectoryArrays(std::vector<sim::TrajectorySample>&& samples, double dt_s);

/// A tick for RunReleased that calls progress(done, total) whenever `done` has moved since the
/// last call; none when `progress` is None. `done` must outlive the tick.
std::function<void()> ProgressTick(const py::object& progress, const std::atomic<std::size_t>& done, std::size_t total);

/// Runs `body` without the GIL, polling for Ctrl-C every `poll_ms` while it runs on another
/// thread: on a pending KeyboardInterrupt, `stop` is raised and the interrupt re-raised once
/// `body` returns. `tick` (if set) is called with the GIL held at every poll.
void RunReleased(const std::function<void()>& body, std::atomic<bool>& stop, const std::function<void()>& tick = {},
                 int poll_ms = 50);

}  // namespace firetrack::python
