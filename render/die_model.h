// The die drawn for a cube particle: a rounded cube of edge 1 centred at the origin, with
// painted pips (dark discs lying a hair above the flat part of each face). Faces: +x 1,
// -x 6, +y 2, -y 5, +z 3, -z 4, so opposite faces sum to 7 and 1, 2, 3 run counter-clockwise
// around their shared corner, as on a Western die. The same model is saved as
// assets/die.ply (vertex colours) for other tools; a test checks the file is this output.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace packsim::render {

struct DieVertex {
  Eigen::Vector3f position;  // edge 1, centred
  Eigen::Vector3f normal;    // unit, outward
  float pip = 0;             // 1 on a pip, 0 on the body
};

struct DieModel {
  std::vector<DieVertex> vertices;
  std::vector<unsigned> indices;  // triangles, counter-clockwise seen from outside
};

// rounding: edge/corner radius over the edge, 0 <= rounding < 0.5 (packsim's default cube
// has 0.0005 m on 0.005 m, 0.1). Throws std::invalid_argument outside that range.
DieModel make_die_model(double rounding = 0.1);

// ASCII PLY with per-vertex normals and colours (ivory body, near-black pips); numbers in the
// shortest form that reads back exactly, so the text is reproducible byte for byte.
std::string die_model_ply(const DieModel& model);

// The pip centres of face value 1..6 in the face's own (u, v) coordinates, edge 1.
std::vector<Eigen::Vector2f> pip_layout(int value);

}  // namespace packsim::render
