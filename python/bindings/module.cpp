// The extension module firetrack._firetrack: what python/firetrack/__init__.py wraps
// (docs/python.md). Each part binds workflow/ and env/ functions; no simulation code is here.

#include <pybind11/stl.h>

#include "bindings/common.hpp"
#include "bindings/parts.hpp"
#include "config/embedded_models.hpp"

namespace firetrack::python {

void BindModels(py::module_& m) {
  m.def(
      "_shipped",
      [](const std::string& kind) {
        const std::string dir = "models/" + kind;
        return config::EmbeddedNames(dir);
      },
      py::arg("kind"), "The embedded model names of models/KIND (scenarios, gains, airframes, experiments, studies).");
}

}  // namespace firetrack::python

PYBIND11_MODULE(_firetrack, m) {
  namespace fp = firetrack::python;
  m.doc() = "firetrack's C++ core: runs, batches, studies and the multi-UAV environment (docs/python.md).";
  fp::RegisterErrors(m);
  fp::BindModels(m);
  fp::BindRuns(m);
  fp::BindEnv(m);
  fp::BindStudies(m);
}
