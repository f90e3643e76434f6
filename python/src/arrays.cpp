#include "arrays.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace packsim::python {

namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Integers = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

py::array_t<double> vector_array(const std::vector<double>& v) {
  py::array_t<double> a(py::ssize_t(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::array_t<double> triple_array(const Eigen::Vector3d& v) {
  py::array_t<double> a(3);
  for (int k = 0; k < 3; ++k) a.mutable_data()[k] = v[k];
  return a;
}

std::string shape_of(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// A float64 array of `count` rows of `width` values (width 0: a 1-d array of count values);
// a scalar is broadcast to every row when `scalar_ok`.
Doubles rows(const py::object& o, const char* name, std::size_t count, int width, bool scalar_ok) {
  auto a = Doubles::ensure(o);
  if (!a) throw std::invalid_argument(std::string(name) + " must be an array of numbers");
  if (scalar_ok && a.ndim() == 0) {
    if (!std::isfinite(*a.data())) {
      throw std::invalid_argument(std::string(name) + " must be finite (got " + std::to_string(*a.data()) + ")");
    }
    Doubles b(static_cast<py::ssize_t>(count), nullptr);
    std::fill(b.mutable_data(), b.mutable_data() + count, *a.data());
    return b;
  }
  const bool ok = width == 0 ? a.ndim() == 1 && std::size_t(a.shape(0)) == count
                             : a.ndim() == 2 && std::size_t(a.shape(0)) == count && a.shape(1) == width;
  if (!ok) {
    const std::string expected = width == 0 ? "(" + std::to_string(count) + ",)"
                                            : "(" + std::to_string(count) + ", " + std::to_string(width) + ")";
    throw std::invalid_argument(std::string(name) + " must have shape " + expected + (scalar_ok ? " or be a number" : "") +
                                " (got shape " + shape_of(a) + ")");
  }
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a.data()[i])) {
      throw std::invalid_argument(std::string(name) + " must be finite (got " + std::to_string(a.data()[i]) +
                                  " at flat index " + std::to_string(i) + ")");
    }
  }
  return a;
}

// Integers (ids, types) given as any integer array.
Integers integers(const py::object& o, const char* name, std::size_t count) {
  const py::array raw = py::array::ensure(o);
  const char kind = raw ? raw.dtype().kind() : '?';
  if (kind != 'i' && kind != 'u') throw std::invalid_argument(std::string(name) + " must be an array of integers");
  auto a = Integers::ensure(raw);
  if (a.ndim() != 1 || std::size_t(a.shape(0)) != count) {
    throw std::invalid_argument(std::string(name) + " must have shape (" + std::to_string(count) + ",) (got shape " +
                                shape_of(a) + ")");
  }
  return a;
}

}  // namespace

namespace {

py::dict frame_dict_with(const Snapshot& s, const std::vector<std::pair<std::string, const std::vector<double>*>>& columns) {
  const py::ssize_t n = py::ssize_t(s.particles.size());
  py::array_t<std::int64_t> ids(n);
  py::array_t<std::int32_t> types(n);
  py::array_t<double> positions({n, py::ssize_t(3)}), quaternions({n, py::ssize_t(4)}), radii(n),
      half_extents({n, py::ssize_t(3)});
  for (py::ssize_t i = 0; i < n; ++i) {
    const ParticleRecord& p = s.particles[size_t(i)];
    ids.mutable_at(i) = p.id;
    types.mutable_at(i) = p.type;
    for (int k = 0; k < 3; ++k) {
      positions.mutable_at(i, k) = p.position_m[k];
      half_extents.mutable_at(i, k) = p.half_extents_m[k];
    }
    quaternions.mutable_at(i, 0) = p.orientation.w();
    quaternions.mutable_at(i, 1) = p.orientation.x();
    quaternions.mutable_at(i, 2) = p.orientation.y();
    quaternions.mutable_at(i, 3) = p.orientation.z();
    radii.mutable_at(i) = p.radius_m;
  }
  py::dict cols;
  for (const auto& [name, values] : columns) cols[py::str(name)] = vector_array(*values);
  py::dict d;
  d["ids"] = ids;
  d["types"] = types;
  d["positions"] = positions;
  d["quaternions"] = quaternions;
  d["radii"] = radii;
  d["half_extents"] = half_extents;
  d["step"] = s.step;
  d["box_lo"] = triple_array(s.box_lo_m);
  d["box_hi"] = triple_array(s.box_hi_m);
  d["columns"] = cols;
  return d;
}

}  // namespace

py::dict frame_dict(const DumpFrame& frame) {
  std::vector<std::pair<std::string, const std::vector<double>*>> columns;
  for (const std::string& name : frame.extra_order) columns.emplace_back(name, &frame.extra.at(name));
  for (const auto& [name, values] : frame.extra) {  // columns added after reading, if any
    if (std::find(frame.extra_order.begin(), frame.extra_order.end(), name) == frame.extra_order.end()) {
      columns.emplace_back(name, &values);
    }
  }
  return frame_dict_with(frame.snapshot, columns);
}

py::dict frame_dict(const Snapshot& snapshot, const std::vector<ExtraColumn>& extra) {
  std::vector<std::pair<std::string, const std::vector<double>*>> columns;
  for (const ExtraColumn& c : extra) columns.emplace_back(c.name, &c.values);
  return frame_dict_with(snapshot, columns);
}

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

Snapshot snapshot_from_arrays(const PackingArrays& a) {
  auto pos = Doubles::ensure(a.positions);
  if (!pos || pos.ndim() != 2 || pos.shape(1) != 3) {
    throw std::invalid_argument("positions must be an N x 3 array of metres (got " +
                                (pos ? "shape " + shape_of(pos) : std::string("no array")) + ")");
  }
  const std::size_t n = std::size_t(pos.shape(0));
  pos = rows(a.positions, "positions", n, 3, false);
  Snapshot s;
  s.step = a.step;
  s.particles.resize(n);
  const bool has_radii = !a.radii.is_none(), has_half = !a.half_extents.is_none();
  const auto radii = has_radii ? rows(a.radii, "radii", n, 0, true) : Doubles();
  const auto half = has_half ? rows(a.half_extents, "half_extents", n, 3, false) : Doubles();
  const bool has_q = !a.quaternions.is_none();
  const auto q = has_q ? rows(a.quaternions, "quaternions", n, 4, false) : Doubles();
  const bool has_types = !a.types.is_none(), has_ids = !a.ids.is_none();
  const auto types = has_types ? integers(a.types, "types", n) : Integers();
  const auto ids = has_ids ? integers(a.ids, "ids", n) : Integers();
  for (std::size_t i = 0; i < n; ++i) {
    ParticleRecord& p = s.particles[i];
    p.id = has_ids ? int(ids.at(i)) : int(i + 1);
    p.type = has_types ? int(types.at(i)) : 1;
    p.position_m = Eigen::Vector3d(pos.at(i, 0), pos.at(i, 1), pos.at(i, 2));
    if (has_radii) p.radius_m = radii.at(i);
    if (has_half) p.half_extents_m = Eigen::Vector3d(half.at(i, 0), half.at(i, 1), half.at(i, 2));
    if (has_q) {
      // Kept exactly as given (a dump round-trips bit for bit), so it must already be a unit
      // quaternion, by the dump reader's rule.
      p.orientation = Eigen::Quaterniond(q.at(i, 0), q.at(i, 1), q.at(i, 2), q.at(i, 3));
      const double norm = p.orientation.norm();
      if (norm < 1e-12) throw std::invalid_argument("quaternions: row " + std::to_string(i) + " is zero");
      if (std::abs(norm - 1) > kUnitQuaternionTolerance) {
        throw std::invalid_argument("quaternions: row " + std::to_string(i) + " has norm " + std::to_string(norm) +
                                    "; expected unit quaternions (w, x, y, z)");
      }
    }
    if (has_ids && (ids.at(i) < 1 || ids.at(i) > std::numeric_limits<int>::max())) {
      throw std::invalid_argument("ids must be 1 ... 2^31 - 1 (got " + std::to_string(ids.at(i)) + ")");
    }
    if (has_types && (types.at(i) < 1 || types.at(i) > std::numeric_limits<int>::max())) {
      throw std::invalid_argument("types must be >= 1, the material index (got " + std::to_string(types.at(i)) + ")");
    }
  }
  // The box: given, or the particles' bounds grown by their size, as a run's dumps have it.
  if (a.box_lo.is_none() != a.box_hi.is_none()) throw std::invalid_argument("box_lo and box_hi go together: give both or neither");
  if (!a.box_lo.is_none()) {
    const auto lo = rows(a.box_lo, "box_lo", 3, 0, false), hi = rows(a.box_hi, "box_hi", 3, 0, false);
    s.box_lo_m = Eigen::Vector3d(lo.at(0), lo.at(1), lo.at(2));
    s.box_hi_m = Eigen::Vector3d(hi.at(0), hi.at(1), hi.at(2));
  } else if (n > 0) {
    s.box_lo_m = s.box_hi_m = s.particles[0].position_m;
    for (const ParticleRecord& p : s.particles) {
      const double reach = std::max(p.radius_m, p.half_extents_m.norm());
      s.box_lo_m = s.box_lo_m.cwiseMin(p.position_m - Eigen::Vector3d::Constant(reach));
      s.box_hi_m = s.box_hi_m.cwiseMax(p.position_m + Eigen::Vector3d::Constant(reach));
    }
  }
  return s;
}

std::vector<ExtraColumn> columns_from_dict(const py::object& columns, std::size_t count) {
  std::vector<ExtraColumn> out;
  if (columns.is_none()) return out;
  for (const auto& [key, value] : columns.cast<py::dict>()) {
    const std::string name = py::str(key);
    const bool one_word = !name.empty() && std::none_of(name.begin(), name.end(), [](unsigned char c) { return c <= ' ' || c == 0x7F; });
    if (!one_word) throw std::invalid_argument("columns: a column name must be one word with no spaces (got '" + name + "')");
    for (const char* standard : {"id", "type", "x", "y", "z", "quatw", "quati", "quatj", "quatk", "radius", "shapex",
                                 "shapey", "shapez"}) {
      if (name == standard) throw std::invalid_argument("columns: '" + name + "' is a standard column; give it as its own argument");
    }
    const auto a = rows(py::reinterpret_borrow<py::object>(value), ("columns['" + name + "']").c_str(), count, 0, false);
    out.push_back(ExtraColumn{name, std::vector<double>(a.data(), a.data() + count)});
  }
  return out;
}

void fill_sizes_from_scenario(PackingArrays& a, const ParticlesSpec& particles) {
  if (!a.radii.is_none() || !a.half_extents.is_none()) return;
  const std::size_t n = py::len(a.positions);
  if (particles.shape == ParticleShape::Sphere) {
    a.radii = py::float_(0.5 * particles.diameter_m);
    return;
  }
  if (a.quaternions.is_none()) {
    throw std::invalid_argument("quaternions: dice need their orientations (the scenario's particles are cubes)");
  }
  Doubles half({py::ssize_t(n), py::ssize_t(3)});
  std::fill(half.mutable_data(), half.mutable_data() + 3 * n, 0.5 * particles.edge_m);
  a.half_extents = half;
}

DumpFrame dump_frame_of(const PackingArrays& a, const py::object& columns) {
  DumpFrame frame;
  frame.snapshot = snapshot_from_arrays(a);
  for (ExtraColumn& c : columns_from_dict(columns, frame.snapshot.particles.size())) {
    frame.extra_order.push_back(c.name);
    frame.extra[c.name] = std::move(c.values);
  }
  return frame;
}

}  // namespace packsim::python
