// How particles change lattice nodes through the frames of a trajectory. A buried vacancy
// is made, not left: in the flagship runs a landing knocks a sphere that has a sphere above
// it off its node, into an open node beside it, and the hole stays unless the sphere above
// tips in (docs/lab/2026-12-17-flagship-studies.md, "Fourteen seeds"). This list shows every such move and
// whether, and when, the node it left was filled again, so the rate of knocks and of their
// healing can be counted instead of traced by hand.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/ideal_lattice.h"
#include "io/snapshot.h"

namespace packsim {

struct NodeMove {
  int frame = 0;          // 0-based frame in which the particle is first seen on its new node
  std::int64_t step = 0;  // that frame's time step
  int id = 0;             // the particle
  int from_node = 0, from_layer = 0;  // the node it occupied last (IdealLattice indices, 1-based layers)
  int to_node = 0, to_layer = 0;
  // Occupied nodes above from_node (IdealLattice::above) in the frame before `frame`: > 0
  // means the move opened a hole under a particle.
  int covered = 0;
  // The first frame from `frame` on in which from_node is occupied again, and by whom; -1
  // and 0 when it never is within the trajectory.
  int refilled_frame = -1;
  int refilled_id = 0;
};

// Every move of every particle between nodes, in frame order, then by id. A particle
// occupies a node as in fit_lattice (within `occupy_tolerance_d` spacings, first particle
// of a frame when two are there); a particle between nodes in some frames keeps the last
// node it occupied, so a move seen across a gap of frames is one move. Particles are
// matched across frames by id; a particle new in a frame has not moved. Frames should come
// from one run, oldest first. O(frames x particles) plus one lattice fit per frame.
std::vector<NodeMove> node_moves(const std::vector<Snapshot>& frames, const IdealLattice& lattice,
                                 double occupy_tolerance_d);

// CSV with header frame,step,id,from_node,from_layer,to_node,to_layer,covered,
// refilled_frame,refilled_id; one row per move.
std::string node_moves_csv(const std::vector<NodeMove>& moves);

}  // namespace packsim
