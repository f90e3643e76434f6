#include "analysis/node_moves.h"

#include <algorithm>
#include <cstdio>

namespace packsim {

namespace {

// Per node, the id of the particle occupying it in `frame`, 0 when empty (ids start at 1).
std::vector<int> occupant_ids(const Snapshot& frame, const IdealLattice& lattice, double occupy_tolerance_d) {
  std::vector<Eigen::Vector3d> centres_m;
  centres_m.reserve(frame.particles.size());
  for (const ParticleRecord& p : frame.particles) centres_m.push_back(p.position_m);
  const LatticeFit fit = fit_lattice(centres_m, lattice, occupy_tolerance_d);
  std::vector<int> ids(lattice.nodes_m.size(), 0);
  for (size_t node = 0; node < ids.size(); ++node) {
    const int occupant = fit.occupant[node];
    if (occupant >= 0) ids[node] = frame.particles[size_t(occupant)].id;
  }
  return ids;
}

}  // namespace

std::vector<NodeMove> node_moves(const std::vector<Snapshot>& frames, const IdealLattice& lattice,
                                 double occupy_tolerance_d) {
  int max_id = 0;
  for (const Snapshot& f : frames) {
    for (const ParticleRecord& p : f.particles) max_id = std::max(max_id, p.id);
  }
  std::vector<std::vector<int>> occupied_by;  // per frame, per node: id or 0
  occupied_by.reserve(frames.size());
  std::vector<int> last_node(size_t(max_id) + 1, -1);  // per id
  std::vector<NodeMove> moves;
  for (size_t f = 0; f < frames.size(); ++f) {
    occupied_by.push_back(occupant_ids(frames[f], lattice, occupy_tolerance_d));
    const std::vector<int>& now = occupied_by.back();
    const size_t first_of_frame = moves.size();
    for (size_t node = 0; node < now.size(); ++node) {
      const int id = now[node];
      if (id <= 0) continue;
      const int from = last_node[size_t(id)];
      if (from >= 0 && from != int(node)) {
        NodeMove m;
        m.frame = int(f);
        m.step = frames[f].step;
        m.id = id;
        m.from_node = from;
        m.from_layer = lattice.layer[size_t(from)];
        m.to_node = int(node);
        m.to_layer = lattice.layer[node];
        // The particle occupied `from` in an earlier frame, so there is a frame before f.
        for (int above : lattice.above[size_t(from)]) m.covered += occupied_by[f - 1][size_t(above)] > 0;
        moves.push_back(m);
      }
      last_node[size_t(id)] = int(node);
    }
    std::sort(moves.begin() + long(first_of_frame), moves.end(),
              [](const NodeMove& a, const NodeMove& b) { return a.id < b.id; });
  }
  for (NodeMove& m : moves) {
    for (size_t g = size_t(m.frame); g < occupied_by.size(); ++g) {
      const int id = occupied_by[g][size_t(m.from_node)];
      if (id > 0) {
        m.refilled_frame = int(g);
        m.refilled_id = id;
        break;
      }
    }
  }
  return moves;
}

std::string node_moves_csv(const std::vector<NodeMove>& moves) {
  std::string out = "frame,step,id,from_node,from_layer,to_node,to_layer,covered,refilled_frame,refilled_id\n";
  char row[200];
  for (const NodeMove& m : moves) {
    std::snprintf(row, sizeof row, "%d,%lld,%d,%d,%d,%d,%d,%d,%d,%d\n", m.frame, static_cast<long long>(m.step), m.id,
                  m.from_node, m.from_layer, m.to_node, m.to_layer, m.covered, m.refilled_frame, m.refilled_id);
    out += row;
  }
  return out;
}

}  // namespace packsim
