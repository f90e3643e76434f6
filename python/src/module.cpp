// packsim._packsim: the native half of the Python module (docs/python.md).
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "sim/world.h"

PYBIND11_MODULE(_packsim, m) {
  m.doc() = "packsim's C++ core: scenarios, runs, dumps, analysis and rendering (use the packsim package).";
  m.attr("version") = PACKSIM_VERSION;
  m.attr("bullet_version") = packsim::World::bullet_version();
  m.attr("bullet_precision") = packsim::World::bullet_precision();
  packsim::python::add_errors(m);
  packsim::python::add_scenario(m);
  packsim::python::add_run(m);
  packsim::python::add_packing(m);
  packsim::python::add_render(m);
}
