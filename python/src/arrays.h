// Conversions between packsim's plain data (Snapshot, dump columns, Image) and numpy arrays.
// Arrays are in SI units as in the dumps: positions and radii in metres, quaternions w first
// (body -> world). Shapes and dtypes are checked here, with one sentence naming the argument.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "io/lammps_dump.h"
#include "io/snapshot.h"

namespace packsim::python {

namespace py = pybind11;

// {"ids", "types", "positions", "quaternions", "radii", "half_extents", "step",
//  "box_lo", "box_hi", "columns": {name: float64 array}}: what packsim.Frame is built from.
py::dict frame_dict(const Snapshot& snapshot, const std::map<std::string, std::vector<double>>& columns);
py::dict frame_dict(const Snapshot& snapshot, const std::vector<ExtraColumn>& columns);

// The arrays of one packing, as packsim.analyze / render / write_dump take them. Optional ones
// may be None: ids default to 1..N, types to 1, quaternions to identity, radii and half
// extents to 0 (a sphere has a radius, a die half extents); the box to the particles' bounds.
struct PackingArrays {
  py::object positions = py::none(), radii = py::none(), half_extents = py::none(), quaternions = py::none(),
             types = py::none(), ids = py::none();
  std::int64_t step = 0;
  py::object box_lo = py::none(), box_hi = py::none();
};

// Throws std::invalid_argument (Python ValueError) for a wrong shape or a non-finite value.
Snapshot snapshot_from_arrays(const PackingArrays& a);

// {name: 1-d array of N values} -> dump columns; each must have one value per particle.
std::map<std::string, std::vector<double>> columns_from_dict(const py::object& columns, std::size_t count);

}  // namespace packsim::python
