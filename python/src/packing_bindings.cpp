// Packings: LAMMPS dumps read and written by the CLI's own reader and writer, and the
// structure analysis of `packsim analyze` on arrays.
#include <sstream>

#include <pybind11/stl.h>

#include "analysis/packing_analysis.h"
#include "arrays.h"
#include "bindings.h"
#include "io/atomic_file.h"
#include "io/lammps_dump.h"
#include "releasing_gil.h"
#include "render/command_input.h"
#include "run/output_file.h"
#include "run/prepare_run.h"

namespace packsim::python {

namespace {

template <class T, class F>
py::array_t<T> label_array(std::size_t n, F value) {
  py::array_t<T> a(py::ssize_t(n), nullptr);
  for (std::size_t i = 0; i < n; ++i) a.mutable_data()[i] = value(i);
  return a;
}

py::object doubles_or_none(const std::vector<double>& v) {
  if (v.empty()) return py::none();
  return label_array<double>(v.size(), [&](std::size_t i) { return v[i]; });
}

// The per-particle labels of an analysis; a label that does not apply is None.
py::dict labels(const PackingAnalysis& a) {
  const std::size_t n = std::size_t(a.particles);
  py::dict d;
  d["structure"] = a.spheres ? py::object(label_array<std::int8_t>(n, [&](std::size_t i) { return std::int8_t(a.structure[i]); }))
                             : py::object(py::none());
  d["interior"] = label_array<bool>(n, [&](std::size_t i) { return bool(a.interior[i]); });
  d["touching_wall"] = label_array<bool>(n, [&](std::size_t i) { return bool(a.touching_wall[i]); });
  d["node_distance_d"] = doubles_or_none(a.node_distance_d);
  d["local_packing_fraction"] = doubles_or_none(a.local_packing_fraction);
  d["misorientation_deg"] = doubles_or_none(a.misorientation_deg);
  d["local_p4"] = doubles_or_none(a.local_p4);
  return d;
}

// vacancies.csv as a list of dicts, one per vacancy.
py::list vacancies(const PackingAnalysis& a) {
  py::list out;
  for (const VacancyRecord& v : a.vacancy_list) {
    py::dict d;
    d["node"] = v.node;
    d["layer"] = v.layer;
    d["position"] = py::make_tuple(v.node_m.x(), v.node_m.y(), v.node_m.z());
    d["covering_ids"] = v.covering_ids;
    d["nearest_id"] = v.nearest_id;
    d["nearest_distance_d"] = v.nearest_distance_d;
    d["shell_ids"] = v.shell_ids;
    out.append(d);
  }
  return out;
}

}  // namespace

void add_packing(py::module_& m) {
  m.def(
      "read_dump",
      [](const std::string& path, int frame) {
        std::vector<DumpFrame> frames;
        {
          py::gil_scoped_release release;
          frames = render::read_dump_frames(path);
        }
        const int n = int(frames.size());
        const int i = frame < 0 ? n + frame : frame;
        if (i < 0 || i >= n) {
          throw py::index_error("frame " + std::to_string(frame) + " is out of range: '" + path + "' has " +
                                std::to_string(n) + " frame" + (n == 1 ? "" : "s"));
        }
        return frame_dict(frames[size_t(i)]);
      },
      py::arg("path"), py::arg("frame"));
  m.def(
      "read_dump_frames",
      [](const std::string& path) {
        std::vector<DumpFrame> frames;
        {
          py::gil_scoped_release release;
          frames = render::read_dump_frames(path);
        }
        py::list out;
        for (const DumpFrame& f : frames) out.append(frame_dict(f));
        return out;
      },
      py::arg("path"));
  m.def(
      "write_dump",
      [](const std::string& path, py::object positions, py::object radii, py::object half_extents,
         py::object quaternions, py::object types, py::object ids, std::int64_t step, py::object box_lo,
         py::object box_hi, py::object columns, bool force) {
        PackingArrays a = packing_arrays(positions, radii, half_extents, quaternions, types, ids);
        a.step = step;
        a.box_lo = box_lo;
        a.box_hi = box_hi;
        const Snapshot s = snapshot_from_arrays(a);
        const std::vector<ExtraColumn> extra = columns_from_dict(columns, s.particles.size());
        check_output_file(path, force, "path");
        py::gil_scoped_release release;
        std::ostringstream text;
        write_lammps_frame(text, s, extra);
        write_file_atomically(path, text.str());
      },
      py::arg("path"), py::arg("positions"), py::arg("radii"), py::arg("half_extents"), py::arg("quaternions"),
      py::arg("types"), py::arg("ids"), py::arg("step"), py::arg("box_lo"), py::arg("box_hi"), py::arg("columns"),
      py::arg("force"));
  m.def(
      "analyze",
      [](const NativeScenario& scenario, py::object positions, py::object radii, py::object half_extents,
         py::object quaternions, py::object types, py::object ids) {
        PackingArrays arrays = packing_arrays(positions, radii, half_extents, quaternions, types, ids);
        fill_sizes_from_scenario(arrays, scenario.spec.particles);
        const Snapshot s = snapshot_from_arrays(arrays);
        if (s.particles.empty()) throw std::invalid_argument("positions: the packing has zero particles: nothing to analyse");
        std::atomic<bool> never{false};
        const PackingAnalysis a = run_releasing_gil(
            [&] {
              const PreparedRun run = prepare_run(scenario.spec);
              return analyze_packing(s, run.spec, run.container);
            },
            never);
        py::dict d;
        d["analysis_json"] = analysis_json(a).dump();
        d["labels"] = labels(a);
        d["vacancies"] = vacancies(a);
        return d;
      },
      py::arg("scenario"), py::arg("positions"), py::arg("radii"), py::arg("half_extents"), py::arg("quaternions"),
      py::arg("types"), py::arg("ids"));
}

}  // namespace packsim::python
