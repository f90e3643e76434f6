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
#include "run/prepare_run.h"

namespace packsim::python {

namespace {

PackingArrays packing_arrays(py::object positions, py::object radii, py::object half_extents, py::object quaternions,
                             py::object types, py::object ids) {
  PackingArrays a;
  a.positions = std::move(positions);
  a.radii = std::move(radii);
  a.half_extents = std::move(half_extents);
  a.quaternions = std::move(quaternions);
  a.types = std::move(types);
  a.ids = std::move(ids);
  return a;
}

template <class T>
py::array_t<T> label_array(std::size_t n, const std::function<T(std::size_t)>& value) {
  py::array_t<T> a(py::ssize_t(n), nullptr);
  for (std::size_t i = 0; i < n; ++i) a.mutable_data()[i] = value(i);
  return a;
}

py::array_t<double> doubles(const std::vector<double>& v) {
  return label_array<double>(v.size(), [&](std::size_t i) { return v[i]; });
}

// The per-particle labels of an analysis; a label that does not apply is None.
py::dict labels(const PackingAnalysis& a) {
  const std::size_t n = std::size_t(a.particles);
  py::dict d;
  d["structure"] = a.spheres ? py::object(label_array<std::int8_t>(n, [&](std::size_t i) { return std::int8_t(a.structure[i]); }))
                             : py::none();
  d["interior"] = label_array<bool>(n, [&](std::size_t i) { return bool(a.interior[i]); });
  d["touching_wall"] = label_array<bool>(n, [&](std::size_t i) { return bool(a.touching_wall[i]); });
  d["node_distance_d"] = a.node_distance_d.empty() ? py::object(py::none()) : py::object(doubles(a.node_distance_d));
  d["local_packing_fraction"] =
      a.local_packing_fraction.empty() ? py::object(py::none()) : py::object(doubles(a.local_packing_fraction));
  d["misorientation_deg"] = a.misorientation_deg.empty() ? py::object(py::none()) : py::object(doubles(a.misorientation_deg));
  d["local_p4"] = a.local_p4.empty() ? py::object(py::none()) : py::object(doubles(a.local_p4));
  return d;
}

}  // namespace

void add_packing(py::module_& m) {
  m.def(
      "read_dump",
      [](const std::string& path, int frame) {
        DumpFrame f;
        {
          py::gil_scoped_release release;
          f = render::read_dump_frame(path, frame);
        }
        return frame_dict(f.snapshot, f.extra);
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
        for (const DumpFrame& f : frames) out.append(frame_dict(f.snapshot, f.extra));
        return out;
      },
      py::arg("path"));
  m.def(
      "write_dump",
      [](const std::string& path, py::object positions, py::object radii, py::object half_extents,
         py::object quaternions, py::object types, py::object ids, std::int64_t step, py::object box_lo,
         py::object box_hi, py::object columns) {
        PackingArrays a = packing_arrays(positions, radii, half_extents, quaternions, types, ids);
        a.step = step;
        a.box_lo = box_lo;
        a.box_hi = box_hi;
        const Snapshot s = snapshot_from_arrays(a);
        std::vector<ExtraColumn> extra;
        for (auto& [name, values] : columns_from_dict(columns, s.particles.size())) extra.push_back({name, values});
        py::gil_scoped_release release;
        std::ostringstream text;
        write_lammps_frame(text, s, extra);
        write_file_atomically(path, text.str());
      },
      py::arg("path"), py::arg("positions"), py::arg("radii"), py::arg("half_extents"), py::arg("quaternions"),
      py::arg("types"), py::arg("ids"), py::arg("step"), py::arg("box_lo"), py::arg("box_hi"),
      py::arg("columns"));
  m.def(
      "analyze",
      [](const NativeScenario& scenario, py::object positions, py::object radii, py::object half_extents,
         py::object quaternions, py::object types, py::object ids) {
        const Snapshot s = snapshot_from_arrays(packing_arrays(positions, radii, half_extents, quaternions, types, ids));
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
        return d;
      },
      py::arg("scenario"), py::arg("positions"), py::arg("radii"), py::arg("half_extents"), py::arg("quaternions"),
      py::arg("types"), py::arg("ids"));
}

}  // namespace packsim::python
