// The parts of the native module packsim._packsim, one file each. The Python package
// (python/packsim/) wraps them in numpy-facing classes; no logic lives here beyond conversions.
#pragma once

#include <pybind11/pybind11.h>

#include "scenario/scenario_spec.h"

namespace packsim::python {

namespace py = pybind11;

// The scenario as read (not yet prepared): what Scenario.load / from_toml hold.
struct NativeScenario {
  ScenarioSpec spec;
};

void add_errors(py::module_& m);     // packsim.InputError and its translation from C++
void add_scenario(py::module_& m);   // reading, validating, resolving scenarios
void add_run(py::module_& m);        // run, resume
void add_packing(py::module_& m);    // read_dump, write_dump, analyze
void add_render(py::module_& m);     // render to an array or a PNG

}  // namespace packsim::python
