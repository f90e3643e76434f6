// Node moves on a synthetic HSP bed acted out frame by frame: a covered sphere knocked
// sideways into the open node beside it, then the sphere above it tipping into the hole,
// as the flagship's traced vacancies formed and healed (docs/performance.md).
#include "analysis/node_moves.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "geometry/hsp_lattice.h"

namespace packsim {
namespace {

using Eigen::Vector3d;

constexpr double kD = 0.005;

IdealLattice hsp_lattice() {
  ContainerSpec c;
  c.kind = ContainerKind::Tetra1;
  c.edge_m = 0.15;
  return *ideal_lattice(c, ParticleShape::Sphere, kD, hsp_layer_centre_height_m(kD, 6));
}

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// Layers 1-3 full and layer 4 full but for node `open`; one sphere in layer 5 on `lid`,
// above `covered` (a layer-4 node beside `open`) and not above `open`.
struct Bed {
  int covered = -1, open = -1, lid = -1;
};

Bed choose_bed(const IdealLattice& lattice) {
  Bed b;
  for (size_t a = 0; a < lattice.nodes_m.size() && b.lid < 0; ++a) {
    if (lattice.layer[a] != 4) continue;
    for (size_t e = 0; e < lattice.nodes_m.size() && b.lid < 0; ++e) {
      if (lattice.layer[e] != 4 || std::abs((lattice.nodes_m[a] - lattice.nodes_m[e]).norm() - kD) > 1e-9) continue;
      for (size_t l = 0; l < lattice.nodes_m.size(); ++l) {
        const bool over_a = contains(lattice.above[a], int(l)), over_e = contains(lattice.above[e], int(l));
        if (over_a && !over_e) {
          b = Bed{int(a), int(e), int(l)};
          break;
        }
      }
    }
  }
  return b;
}

ParticleRecord sphere(int id, const Vector3d& p) {
  ParticleRecord r;
  r.id = id;
  r.position_m = p;
  r.radius_m = kD / 2;
  return r;
}

// The bed as a frame: particle id = node index + 1; `moved` (id) sits at `at` instead.
Snapshot frame(const IdealLattice& lattice, const Bed& bed, std::int64_t step,
               const std::vector<std::pair<int, Vector3d>>& moved = {}) {
  Snapshot s;
  s.step = step;
  for (size_t n = 0; n < lattice.nodes_m.size(); ++n) {
    const bool in_bed = lattice.layer[n] <= 4 && int(n) != bed.open;
    if (in_bed || int(n) == bed.lid) s.particles.push_back(sphere(int(n) + 1, lattice.nodes_m[n]));
  }
  for (const auto& [id, at] : moved) {
    for (ParticleRecord& p : s.particles) {
      if (p.id == id) p.position_m = at;
    }
  }
  return s;
}

TEST(NodeMoves, AKnockOpensAHoleUnderItsCoverAndTheCoverTippingInFillsIt) {
  const IdealLattice lattice = hsp_lattice();
  const Bed bed = choose_bed(lattice);
  ASSERT_GE(bed.lid, 0);
  const int knocked = bed.covered + 1, cover = bed.lid + 1;
  const Vector3d& open_m = lattice.nodes_m[size_t(bed.open)];
  const Vector3d& covered_m = lattice.nodes_m[size_t(bed.covered)];
  const std::vector<Snapshot> frames = {
      frame(lattice, bed, 100),
      frame(lattice, bed, 200, {{knocked, open_m}}),                        // knocked sideways
      frame(lattice, bed, 300, {{knocked, open_m}, {cover, covered_m}}),  // the cover tips in
  };
  const std::vector<NodeMove> moves = node_moves(frames, lattice, 0.15);
  ASSERT_EQ(moves.size(), 2u);
  const NodeMove& knock = moves[0];
  EXPECT_EQ(knock.frame, 1);
  EXPECT_EQ(knock.step, 200);
  EXPECT_EQ(knock.id, knocked);
  EXPECT_EQ(knock.from_node, bed.covered);
  EXPECT_EQ(knock.to_node, bed.open);
  EXPECT_EQ(knock.from_layer, 4);
  EXPECT_EQ(knock.to_layer, 4);
  EXPECT_EQ(knock.covered, 1);  // the one sphere of layer 5
  EXPECT_EQ(knock.refilled_frame, 2);
  EXPECT_EQ(knock.refilled_id, cover);
  const NodeMove& tip = moves[1];
  EXPECT_EQ(tip.frame, 2);
  EXPECT_EQ(tip.id, cover);
  EXPECT_EQ(tip.from_layer, 5);
  EXPECT_EQ(tip.to_layer, 4);
  EXPECT_EQ(tip.to_node, bed.covered);
  EXPECT_EQ(tip.covered, 0);
  EXPECT_EQ(tip.refilled_frame, -1);  // nothing came to the top again
  EXPECT_EQ(tip.refilled_id, 0);
  EXPECT_EQ(node_moves_csv(moves),
            "frame,step,id,from_node,from_layer,to_node,to_layer,covered,refilled_frame,refilled_id\n"
            "1,200," + std::to_string(knocked) + "," + std::to_string(bed.covered) + ",4," + std::to_string(bed.open) +
                ",4,1,2," + std::to_string(cover) + "\n"
            "2,300," + std::to_string(cover) + "," + std::to_string(bed.lid) + ",5," + std::to_string(bed.covered) +
                ",4,0,-1,0\n");
}

TEST(NodeMoves, AParticleBetweenNodesKeepsItsLastNodeAndANewParticleHasNotMoved) {
  const IdealLattice lattice = hsp_lattice();
  const Bed bed = choose_bed(lattice);
  ASSERT_GE(bed.lid, 0);
  const int knocked = bed.covered + 1;
  const Vector3d& open_m = lattice.nodes_m[size_t(bed.open)];
  const Vector3d halfway_m = 0.5 * (lattice.nodes_m[size_t(bed.covered)] + open_m);  // 0.5 d off both
  Snapshot with_newcomer = frame(lattice, bed, 300, {{knocked, open_m}});
  with_newcomer.particles.push_back(sphere(1000, lattice.nodes_m[size_t(bed.covered)]));  // fed later, lands there
  const std::vector<Snapshot> frames = {frame(lattice, bed, 100), frame(lattice, bed, 200, {{knocked, halfway_m}}),
                                        with_newcomer};
  const std::vector<NodeMove> moves = node_moves(frames, lattice, 0.15);
  ASSERT_EQ(moves.size(), 1u);
  EXPECT_EQ(moves[0].frame, 2);  // seen on its new node only then
  EXPECT_EQ(moves[0].id, knocked);
  EXPECT_EQ(moves[0].covered, 1);  // counted in frame 1, the one before
  EXPECT_EQ(moves[0].refilled_frame, 2);
  EXPECT_EQ(moves[0].refilled_id, 1000);
  // Within the occupation tolerance a particle has not left its node.
  const Vector3d jiggle_m = lattice.nodes_m[size_t(bed.covered)] + Vector3d(0.1 * kD, 0, 0);
  EXPECT_TRUE(node_moves({frame(lattice, bed, 100), frame(lattice, bed, 200, {{knocked, jiggle_m}})}, lattice, 0.15)
                  .empty());
}

TEST(NodeMoves, AKnockAndItsHealingBetweenTwoFramesCountTheCoverBeforeTheKnock) {
  const IdealLattice lattice = hsp_lattice();
  const Bed bed = choose_bed(lattice);
  ASSERT_GE(bed.lid, 0);
  const int knocked = bed.covered + 1, cover = bed.lid + 1;
  const std::vector<Snapshot> frames = {
      frame(lattice, bed, 100),
      frame(lattice, bed, 200,
            {{knocked, lattice.nodes_m[size_t(bed.open)]}, {cover, lattice.nodes_m[size_t(bed.covered)]}})};
  const std::vector<NodeMove> moves = node_moves(frames, lattice, 0.15);
  ASSERT_EQ(moves.size(), 2u);
  EXPECT_EQ(moves[0].id, knocked);
  EXPECT_EQ(moves[0].covered, 1);  // in frame 0; in frame 1 its cover has already left
  EXPECT_EQ(moves[0].refilled_frame, 1);
  EXPECT_EQ(moves[0].refilled_id, cover);
  EXPECT_EQ(moves[1].id, cover);
}

}  // namespace
}  // namespace packsim
