// Scenarios: read from a file or from text, with --set overrides, validated and resolved by
// the same code as `packsim validate` and scenario.resolved.toml.
#include <pybind11/stl.h>

#include "bindings.h"
#include "run/prepare_run.h"
#include "scenario/scenario_reader.h"
#include "scenario/scenario_writer.h"

namespace packsim::python {

namespace {

std::vector<Override> overrides_of(const std::vector<std::pair<std::string, std::string>>& pairs) {
  std::vector<Override> out;
  for (const auto& [key, value] : pairs) out.push_back(Override{key, value});
  return out;
}

}  // namespace

void add_scenario(py::module_& m) {
  py::class_<NativeScenario>(m, "NativeScenario")
      .def_static(
          "read",
          [](const std::string& path, const std::vector<std::pair<std::string, std::string>>& overrides) {
            return NativeScenario{read_scenario(path, overrides_of(overrides))};
          },
          py::arg("path"), py::arg("overrides"))
      .def_static(
          "read_text",
          [](const std::string& text, const std::string& name,
             const std::vector<std::pair<std::string, std::string>>& overrides) {
            return NativeScenario{read_scenario_text(text, name, overrides_of(overrides))};
          },
          py::arg("text"), py::arg("name"), py::arg("overrides"))
      // The scenario.resolved.toml a run of it writes (every value used, defaults included).
      .def("resolved_toml", [](const NativeScenario& s) { return write_resolved_toml(prepare_run(s.spec).spec); })
      .def_property_readonly("source_file", [](const NativeScenario& s) { return s.spec.source_file; })
      .def_property_readonly("precision", [](const NativeScenario& s) { return std::string(to_string(s.spec.solver.precision)); });
  m.def("known_scenario_keys", &known_scenario_keys);
}

}  // namespace packsim::python
