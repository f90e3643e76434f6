#include "io/lammps_dump.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <sstream>
#include <set>
#include <stdexcept>

#include "io/printable_text.h"

namespace packsim {

namespace {

const char* const kStandardColumns[] = {"id",    "type",  "x",      "y",      "z",
                                        "quatw", "quati", "quatj",  "quatk",  "radius",
                                        "shapex", "shapey", "shapez"};

void put(std::string& line, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " %.17g", v);
  line += buf;
}

}  // namespace

void write_lammps_frame(std::ostream& out, const Snapshot& s, const std::vector<ExtraColumn>& extra) {
  out << "ITEM: TIMESTEP\n" << s.step << "\n";
  out << "ITEM: NUMBER OF ATOMS\n" << s.particles.size() << "\n";
  // ff: fixed (non-periodic) boundaries in all three directions.
  out << "ITEM: BOX BOUNDS ff ff ff\n";
  for (int k = 0; k < 3; ++k) {
    std::string line;
    put(line, s.box_lo_m[k]);
    put(line, s.box_hi_m[k]);
    out << line.substr(1) << "\n";
  }
  out << "ITEM: ATOMS";
  for (const char* c : kStandardColumns) out << ' ' << c;
  for (const ExtraColumn& e : extra) out << ' ' << e.name;
  out << "\n";
  for (size_t i = 0; i < s.particles.size(); ++i) {
    const ParticleRecord& p = s.particles[i];
    std::string line = std::to_string(p.id) + ' ' + std::to_string(p.type);
    for (int k = 0; k < 3; ++k) put(line, p.position_m[k]);
    put(line, p.orientation.w());
    put(line, p.orientation.x());
    put(line, p.orientation.y());
    put(line, p.orientation.z());
    put(line, p.radius_m);
    for (int k = 0; k < 3; ++k) put(line, p.half_extents_m[k]);
    for (const ExtraColumn& e : extra) put(line, e.values.at(i));
    out << line << "\n";
  }
}

namespace {

[[noreturn]] void fail(const std::string& name, int line, const std::string& what) {
  throw std::runtime_error(name + ":" + std::to_string(line) + ": " + what);
}

struct LineReader {
  std::istream& in;
  const std::string& name;
  int line_no = 0;
  bool next(std::string& line) {
    if (!std::getline(in, line)) return false;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  std::string expect(const std::string& what) {
    std::string line;
    if (!next(line)) fail(name, line_no + 1, "unexpected end of file (expected " + what + ")");
    return line;
  }
};

}  // namespace

namespace {

// Limits of a sound dump: ids and types are ints from 1; a quaternion is a unit one
// (kUnitQuaternionTolerance); sizes are metres, so 1 km is a wrong unit.
constexpr double kMaxId = 2147483647.0;
constexpr double kMaxParticleSizeM = 1000.0;
constexpr long long kMaxAtoms = 1000000000;

std::string quoted(const std::string& word) { return "'" + printable(word, 40) + "'"; }

// A whole-word integer ("12", not "12abc", "1e3" or "1.5").
bool parse_integer(const std::string& text, long long& out) {
  if (text.empty() || text.size() > 20) return false;
  std::size_t i = text[0] == '-' || text[0] == '+' ? 1 : 0;
  if (i == text.size()) return false;
  for (std::size_t k = i; k < text.size(); ++k) {
    if (text[k] < '0' || text[k] > '9') return false;
  }
  errno = 0;
  char* end = nullptr;
  out = std::strtoll(text.c_str(), &end, 10);
  return errno == 0 && end == text.c_str() + text.size();
}

// The whitespace-separated words of a line.
std::vector<std::string> words_of(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// A finite number filling the whole word (a NUL or junk after the digits is no number).
double number_in(const std::string& word, const std::string& column, const std::string& name, int line) {
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (end == word.c_str() || end != word.c_str() + word.size()) {
    fail(name, line, "column '" + printable(column, 40) + "' is not a number: " + quoted(word));
  }
  if (!std::isfinite(v)) fail(name, line, "column '" + printable(column, 40) + "' is not finite: " + quoted(word));
  return v;
}

// The standard columns of one row, checked: a particle packsim and OVITO can use.
ParticleRecord particle_of(const std::vector<double>& values, const int (&ci)[13], const std::string& name, int line) {
  auto get = [&](int idx, double fallback) { return idx >= 0 ? values[size_t(idx)] : fallback; };
  const double id = get(ci[0], 0), type = get(ci[1], 1);
  if (!(id >= 1 && id <= kMaxId && id == std::floor(id))) {
    fail(name, line, "id must be an integer 1 ... 2147483647 (got " + printable(std::to_string(id), 40) + ")");
  }
  if (!(type >= 1 && type <= kMaxId && type == std::floor(type))) {
    fail(name, line, "type must be an integer >= 1, the material index (got " + printable(std::to_string(type), 40) + ")");
  }
  ParticleRecord p;
  p.id = int(id);
  p.type = int(type);
  p.position_m = {get(ci[2], 0), get(ci[3], 0), get(ci[4], 0)};
  p.orientation = Eigen::Quaterniond(get(ci[5], 1), get(ci[6], 0), get(ci[7], 0), get(ci[8], 0));
  if (!(std::abs(p.orientation.norm() - 1) <= kUnitQuaternionTolerance)) {
    fail(name, line, "the quaternion (quatw quati quatj quatk) must be a unit one (its norm is " +
                         std::to_string(p.orientation.norm()) + ")");
  }
  p.radius_m = get(ci[9], 0);
  p.half_extents_m = {get(ci[10], 0), get(ci[11], 0), get(ci[12], 0)};
  const double sizes[] = {p.radius_m, p.half_extents_m.x(), p.half_extents_m.y(), p.half_extents_m.z()};
  for (double size_m : sizes) {
    if (!(size_m >= 0 && size_m <= kMaxParticleSizeM)) {
      fail(name, line, "radius and shapex/y/z must be 0 ... 1000 m (got " + std::to_string(size_m) + ")");
    }
  }
  return p;
}

}  // namespace

std::vector<DumpFrame> read_lammps_dump(std::istream& in, const std::string& name) {
  std::vector<DumpFrame> frames;
  LineReader r{in, name};
  std::string line;
  while (r.next(line)) {
    if (line.empty()) continue;
    if (line.rfind("ITEM: TIMESTEP", 0) != 0) fail(name, r.line_no, "expected 'ITEM: TIMESTEP', found " + quoted(line));
    DumpFrame frame;
    const std::string step = r.expect("a timestep");
    long long step_value = 0;
    if (!parse_integer(words_of(step).size() == 1 ? words_of(step)[0] : step, step_value)) {
      fail(name, r.line_no, "the timestep must be an integer (got " + quoted(step) + ")");
    }
    frame.snapshot.step = step_value;
    if (r.expect("ITEM: NUMBER OF ATOMS").rfind("ITEM: NUMBER OF ATOMS", 0) != 0)
      fail(name, r.line_no, "expected 'ITEM: NUMBER OF ATOMS'");
    const std::string count_text = r.expect("an atom count");
    long long count = -1;
    if (!parse_integer(words_of(count_text).size() == 1 ? words_of(count_text)[0] : count_text, count)) {
      fail(name, r.line_no, "the atom count must be an integer (got " + quoted(count_text) + ")");
    }
    if (count < 0 || count > kMaxAtoms) fail(name, r.line_no, "the atom count must be 0 ... 1000000000 (got " + std::to_string(count) + ")");
    if (r.expect("ITEM: BOX BOUNDS").rfind("ITEM: BOX BOUNDS", 0) != 0)
      fail(name, r.line_no, "expected 'ITEM: BOX BOUNDS'");
    for (int k = 0; k < 3; ++k) {
      // lo hi, and a tilt factor in a triclinic box (LAMMPS writes it; packsim ignores it).
      const std::vector<std::string> bounds = words_of(r.expect("box bounds"));
      if (bounds.size() != 2 && bounds.size() != 3) fail(name, r.line_no, "box bounds need two numbers (lo hi)");
      frame.snapshot.box_lo_m[k] = number_in(bounds[0], "box bounds", name, r.line_no);
      frame.snapshot.box_hi_m[k] = number_in(bounds[1], "box bounds", name, r.line_no);
    }
    const std::string header = r.expect("ITEM: ATOMS");
    if (header.rfind("ITEM: ATOMS", 0) != 0) fail(name, r.line_no, "expected 'ITEM: ATOMS ...'");
    const std::vector<std::string> columns = words_of(header.substr(11));
    auto column_index = [&](const std::string& c) -> int {
      for (size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == c) return int(i);
      return -1;
    };
    for (size_t i = 0; i < columns.size(); ++i) {
      if (column_index(columns[i]) != int(i)) fail(name, r.line_no, "column " + quoted(columns[i]) + " is named twice");
    }
    for (const char* required : {"id", "x", "y", "z"}) {
      if (column_index(required) < 0)
        fail(name, r.line_no, std::string("missing column '") + required + "'");
    }
    std::vector<int> extra_columns;
    for (size_t i = 0; i < columns.size(); ++i) {
      bool standard = false;
      for (const char* c : kStandardColumns) standard |= columns[i] == c;
      if (!standard) {
        extra_columns.push_back(int(i));
        frame.extra_order.push_back(columns[i]);
        frame.extra[columns[i]];  // a frame of 0 atoms still has the column, empty
      }
    }
    const int ci[13] = {column_index("id"),    column_index("type"),   column_index("x"),
                        column_index("y"),     column_index("z"),      column_index("quatw"),
                        column_index("quati"), column_index("quatj"),  column_index("quatk"),
                        column_index("radius"), column_index("shapex"), column_index("shapey"),
                        column_index("shapez")};
    std::vector<double> values(columns.size());
    std::set<int> ids;
    for (long long a = 0; a < count; ++a) {
      const std::vector<std::string> row = words_of(r.expect("an atom row"));
      if (row.size() != columns.size()) {
        fail(name, r.line_no, "row has " + std::to_string(row.size()) + " values, header has " + std::to_string(columns.size()));
      }
      for (size_t i = 0; i < columns.size(); ++i) values[i] = number_in(row[i], columns[i], name, r.line_no);
      const ParticleRecord p = particle_of(values, ci, name, r.line_no);
      if (!ids.insert(p.id).second) fail(name, r.line_no, "id " + std::to_string(p.id) + " appears twice in the frame");
      frame.snapshot.particles.push_back(p);
      for (int e : extra_columns) frame.extra[columns[size_t(e)]].push_back(values[size_t(e)]);
    }
    frames.push_back(std::move(frame));
  }
  if (frames.empty()) fail(name, r.line_no, "no frames in the dump");
  return frames;
}

}  // namespace packsim
