#pragma once
// The module's parts, one binding file each (python/bindings/*.cpp).

#include <pybind11/pybind11.h>

namespace firetrack::python {

void BindRuns(pybind11::module_& m);
void BindEnv(pybind11::module_& m);
void BindModels(pybind11::module_& m);
void BindStudies(pybind11::module_& m);

}  // namespace firetrack::python
