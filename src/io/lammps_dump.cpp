#include "io/lammps_dump.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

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

std::vector<DumpFrame> read_lammps_dump(std::istream& in, const std::string& name) {
  std::vector<DumpFrame> frames;
  LineReader r{in, name};
  std::string line;
  while (r.next(line)) {
    if (line.empty()) continue;
    if (line.rfind("ITEM: TIMESTEP", 0) != 0) fail(name, r.line_no, "expected 'ITEM: TIMESTEP', found '" + line + "'");
    DumpFrame frame;
    frame.snapshot.step = std::stoll(r.expect("a timestep"));
    if (r.expect("ITEM: NUMBER OF ATOMS").rfind("ITEM: NUMBER OF ATOMS", 0) != 0)
      fail(name, r.line_no, "expected 'ITEM: NUMBER OF ATOMS'");
    long long count = -1;
    try {
      count = std::stoll(r.expect("an atom count"));
    } catch (const std::exception&) {
      fail(name, r.line_no, "atom count is not a number");
    }
    if (count < 0) fail(name, r.line_no, "negative atom count");
    if (r.expect("ITEM: BOX BOUNDS").rfind("ITEM: BOX BOUNDS", 0) != 0)
      fail(name, r.line_no, "expected 'ITEM: BOX BOUNDS'");
    for (int k = 0; k < 3; ++k) {
      std::istringstream b(r.expect("box bounds"));
      b >> frame.snapshot.box_lo_m[k] >> frame.snapshot.box_hi_m[k];
      if (!b) fail(name, r.line_no, "box bounds need two numbers");
    }
    const std::string header = r.expect("ITEM: ATOMS");
    if (header.rfind("ITEM: ATOMS", 0) != 0) fail(name, r.line_no, "expected 'ITEM: ATOMS ...'");
    std::vector<std::string> columns;
    {
      std::istringstream h(header.substr(11));
      for (std::string c; h >> c;) columns.push_back(c);
    }
    auto column_index = [&](const std::string& c) -> int {
      for (size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == c) return int(i);
      return -1;
    };
    for (const char* required : {"id", "x", "y", "z"}) {
      if (column_index(required) < 0)
        fail(name, r.line_no, std::string("missing column '") + required + "'");
    }
    std::vector<int> extra_columns;
    for (size_t i = 0; i < columns.size(); ++i) {
      bool standard = false;
      for (const char* c : kStandardColumns) standard |= columns[i] == c;
      if (!standard) extra_columns.push_back(int(i));
    }
    const int ci[13] = {column_index("id"),    column_index("type"),   column_index("x"),
                        column_index("y"),     column_index("z"),      column_index("quatw"),
                        column_index("quati"), column_index("quatj"),  column_index("quatk"),
                        column_index("radius"), column_index("shapex"), column_index("shapey"),
                        column_index("shapez")};
    std::vector<double> values(columns.size());
    for (long long a = 0; a < count; ++a) {
      std::istringstream row(r.expect("an atom row"));
      for (size_t i = 0; i < columns.size(); ++i) {
        std::string word;
        if (!(row >> word)) fail(name, r.line_no, "row has " + std::to_string(i) + " values, header has " + std::to_string(columns.size()));
        char* end = nullptr;
        values[i] = std::strtod(word.c_str(), &end);
        if (end == word.c_str() || *end != '\0') fail(name, r.line_no, "column '" + columns[i] + "' is not a number: '" + word + "'");
        if (!std::isfinite(values[i])) fail(name, r.line_no, "column '" + columns[i] + "' is not finite: '" + word + "'");
      }
      auto get = [&](int idx, double fallback) { return idx >= 0 ? values[idx] : fallback; };
      ParticleRecord p;
      p.id = int(get(ci[0], 0));
      p.type = int(get(ci[1], 1));
      p.position_m = {get(ci[2], 0), get(ci[3], 0), get(ci[4], 0)};
      p.orientation = Eigen::Quaterniond(get(ci[5], 1), get(ci[6], 0), get(ci[7], 0), get(ci[8], 0));
      p.radius_m = get(ci[9], 0);
      p.half_extents_m = {get(ci[10], 0), get(ci[11], 0), get(ci[12], 0)};
      frame.snapshot.particles.push_back(p);
      for (int e : extra_columns) frame.extra[columns[e]].push_back(values[e]);
    }
    frames.push_back(std::move(frame));
  }
  if (frames.empty()) fail(name, r.line_no, "no frames in the dump");
  return frames;
}

}  // namespace packsim
