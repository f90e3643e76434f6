#include "geometry/stl_writer.h"

#include <charconv>
#include <string>

#include <Eigen/Geometry>

namespace packsim {

namespace {

// Shortest text that reads back as the same double (std::to_chars), independent of locale
// and stream state: 0.075 rather than 0.074999999999999997.
std::string triple(const Eigen::Vector3d& v) {
  std::string out;
  char buffer[32];
  for (int k = 0; k < 3; ++k) {
    const double x = v[k] == 0 ? 0.0 : v[k];  // no "-0"
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
    if (k > 0) out += ' ';
    out.append(buffer, end);
  }
  return out;
}

}  // namespace

void write_ascii_stl(std::ostream& out, const TriangleMesh& mesh, const std::string& solid_name) {
  out << "solid " << solid_name << "\n";
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices_m[t[0]];
    const Eigen::Vector3d& b = mesh.vertices_m[t[1]];
    const Eigen::Vector3d& c = mesh.vertices_m[t[2]];
    Eigen::Vector3d n = (b - a).cross(c - a);
    n = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
    out << "  facet normal " << triple(n) << "\n"
        << "    outer loop\n"
        << "      vertex " << triple(a) << "\n"
        << "      vertex " << triple(b) << "\n"
        << "      vertex " << triple(c) << "\n"
        << "    endloop\n"
        << "  endfacet\n";
  }
  out << "endsolid " << solid_name << "\n";
}

}  // namespace packsim
