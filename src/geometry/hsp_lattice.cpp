#include "geometry/hsp_lattice.h"

#include <cmath>

namespace packsim {

// Derivation (HSP of Table 1 No. 1, M at the origin, section at height z the right isosceles
// triangle (-s,-s), (s,-s), (s,s) with s = z/sqrt(2)). The walls as inward unit normals:
//   AMC: (1, -1, 0)/sqrt(2)             the vertical plane x = y, a {100} face
//   AMB: (0, sqrt(2/3), 1/sqrt(3))      y = -z/sqrt(2), a {111} face
//   BMC: (-sqrt(2/3), 0, 1/sqrt(3))     x =  z/sqrt(2), a {111} face
// A {111} face meets the horizontal {100} layers along <110> rows, i.e. along the sides of
// the square layer, so the square lattice of side d is aligned with x and y.
// First sphere, at d/2 from all three walls: AMB and BMC give y = -x, AMC gives x - y =
// d/sqrt(2), so x = d/(2 sqrt 2), y = -x, and AMB then gives z = (1 + sqrt 3)/2 d (Eq. 3).
// Layer i (height Hc(i)) is layer 1 shifted by (i-1)(d/2, -d/2), which equals (d/2, d/2) per
// layer modulo the square lattice. Its candidates x = x1 + (i-1)d/2 - j d,
// y = y1 - (i-1)d/2 + k d (j, k >= 0) lie exactly on the shrunk BMC and AMB walls for j = 0
// and k = 0, and the shrunk AMC wall (x - y >= d/sqrt 2) allows j + k <= i - 1: i(i+1)/2
// nodes (Eq. 1), the edge MB's row being j = k = 0.
std::vector<LatticeNode> hsp_fcc_nodes(double d_m, int layers) {
  const double d = d_m;
  const double x1 = d / (2.0 * std::sqrt(2.0)), y1 = -x1;
  std::vector<LatticeNode> nodes;
  if (layers < 1) return nodes;
  nodes.reserve(static_cast<size_t>(layers) * (layers + 1) * (layers + 2) / 6);  // Eq. 2
  for (int i = 1; i <= layers; ++i) {
    const double z = hsp_layer_centre_height_m(d, i);
    const double x0 = x1 + (i - 1) * d / 2, y0 = y1 - (i - 1) * d / 2;
    for (int j = 0; j < i; ++j)
      for (int k = 0; j + k < i; ++k)
        nodes.push_back({Eigen::Vector3d(x0 - j * d, y0 + k * d, z), i});
  }
  return nodes;
}

double hsp_layer_centre_height_m(double d_m, int n) {
  return (1.0 + std::sqrt(3.0)) / 2.0 * d_m + (n - 1) * std::sqrt(2.0) / 2.0 * d_m;  // Eq. 3
}

}  // namespace packsim
