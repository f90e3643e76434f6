// Conversions between packsim's plain data (Snapshot, dump frames, images) and numpy arrays.
// Arrays are in SI units as in the dumps: positions and radii in metres, quaternions w first
// (body -> world). Shapes, dtypes and values are checked here, with one sentence naming the
// argument (ValueError), so that nothing malformed reaches a dump or an analysis.
#pragma once

#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "io/lammps_dump.h"
#include "io/snapshot.h"
#include "scenario/scenario_spec.h"

namespace packsim::python {

namespace py = pybind11;

// {"ids", "types", "positions", "quaternions", "radii", "half_extents", "step", "box_lo",
//  "box_hi", "columns": {name: float64 array}, in the file's order}: a packsim.Frame.
py::dict frame_dict(const DumpFrame& frame);
py::dict frame_dict(const Snapshot& snapshot, const std::vector<ExtraColumn>& columns);

// The arrays of one packing, as packsim.analyze / render / write_dump take them; None where
// not given.
struct PackingArrays {
  py::object positions = py::none(), radii = py::none(), half_extents = py::none(), quaternions = py::none(),
             types = py::none(), ids = py::none();
  std::int64_t step = 0;
  py::object box_lo = py::none(), box_hi = py::none();
};
PackingArrays packing_arrays(py::object positions, py::object radii, py::object half_extents, py::object quaternions,
                             py::object types, py::object ids);

// The snapshot of `a`. Missing arrays: ids 1..N, type 1, identity quaternions, radius and
// half extents 0; the box: the particles' bounds grown by their size. Throws
// std::invalid_argument (ValueError) for a wrong shape, a non-finite value, a quaternion that
// is not a unit one (kUnitQuaternionTolerance), an id or type out of range.
Snapshot snapshot_from_arrays(const PackingArrays& a);

// The particles' sizes from the scenario where the arrays give none: spheres of half
// particles.diameter, dice of half particles.edge (which then need their quaternions).
void fill_sizes_from_scenario(PackingArrays& a, const ParticlesSpec& particles);

// {name: 1-d array of N values} -> dump columns, in the dict's order. A name must be a
// single word that is not a standard column (id, x, radius, ...).
std::vector<ExtraColumn> columns_from_dict(const py::object& columns, std::size_t count);

// A dump frame of the arrays and columns (for the renderer).
DumpFrame dump_frame_of(const PackingArrays& a, const py::object& columns);

}  // namespace packsim::python
