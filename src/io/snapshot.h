// Snapshot: the particles of one moment, as plain data (SI units). The dump writer, the
// analyses and the renderer read snapshots; none of them sees the World.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace packsim {

struct ParticleRecord {
  int id = 0;    // 1-based, in feed order
  int type = 1;  // material index from 1
  Eigen::Vector3d position_m{0, 0, 0};
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
  double radius_m = 0.0;                    // spheres; 0 for cubes
  Eigen::Vector3d half_extents_m{0, 0, 0};  // cubes; 0 for spheres
  double speed_m_per_s = 0;  // of the centre, when taken from a run (not in dumps)
};

struct Snapshot {
  std::int64_t step = 0;
  double time_s = 0.0;
  Eigen::Vector3d box_lo_m{0, 0, 0};  // simulation box for the dump header
  Eigen::Vector3d box_hi_m{0, 0, 0};
  std::vector<ParticleRecord> particles;
};

}  // namespace packsim
