// Feeder: decides where and how the particles of the next batch enter the container.
// The run driver asks for a batch at each feed event and adds the bodies to the World.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sim/world.h"

namespace packsim {

struct FeedContext {
  std::vector<Eigen::Vector3d> particle_positions_m;  // centres of the particles already in
  double particle_clearance_m = 0.0;                  // bounding radius of those particles
};

class Feeder {
 public:
  virtual ~Feeder() = default;
  // Up to `count` new bodies that overlap neither the walls nor each other nor the
  // particles already in. Fewer (possibly none) when the feed cross-section is full.
  virtual std::vector<BodySpec> next_batch(int count, const FeedContext& context) = 0;
};

}  // namespace packsim
