// The ideal FCC packing of spheres of diameter d in the HSP (Table 1 No. 1, paper Appendix 3):
// square {100} layers, layer height d/sqrt(2); the first sphere sits in the apex touching all
// three walls at centre height (1+sqrt(3))/2 d.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace packsim {

struct LatticeNode {
  Eigen::Vector3d position_m;
  int layer;  // 1-based horizontal layer (the paper's i)
};

// All nodes of layers 1..layers, layer by layer; layer i holds i(i+1)/2 nodes (Eq. 1).
std::vector<LatticeNode> hsp_fcc_nodes(double d_m, int layers);

// Centre height of layer n (Eq. 3), n >= 1.
double hsp_layer_centre_height_m(double d_m, int n);

}  // namespace packsim
