#include "geometry/convex_hull.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <libqhull_r/libqhull_r.h>

#include "geometry/geometry_error.h"
#include "geometry/point_tree.h"

namespace packsim {

namespace {

using Eigen::Vector3d;
using Triple = std::array<int, 3>;

double extent_of(const std::vector<Vector3d>& points) {
  Vector3d lo = points.front(), hi = points.front();
  for (const Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).maxCoeff();
}

[[noreturn]] void throw_flat(const std::string& why) {
  throw GeometryError("container.vertices", "container vertices do not span a volume: " + why);
}

// Rejects point sets that lie within tol of a line or a plane, before qhull sees them (it
// would fail on them with its own words): the line through point 0 and the point farthest
// from it, then the plane through those and the point farthest from that line.
void require_volume(const std::vector<Vector3d>& points, double tol) {
  const Vector3d& p0 = points.front();
  auto farthest = [&](auto&& distance) {
    size_t best = 0;
    for (size_t i = 1; i < points.size(); ++i)
      if (distance(points[i]) > distance(points[best])) best = i;
    return points[best];
  };
  const Vector3d e = farthest([&](const Vector3d& p) { return (p - p0).norm(); }) - p0;
  // |e x (p - p0)| / |e| is the distance of p from the line.
  auto from_line = [&](const Vector3d& p) { return e.cross(p - p0).norm() / e.norm(); };
  const Vector3d q = farthest(from_line);
  if (!(from_line(q) > tol)) throw_flat("all points lie on one line");
  const Vector3d normal = e.cross(q - p0).normalized();
  auto from_plane = [&](const Vector3d& p) { return std::abs(normal.dot(p - p0)); };
  if (!(from_plane(farthest(from_plane)) > tol)) throw_flat("all points lie in one plane");
}

struct QhullRun {
  int exit_code = 0;
  std::vector<std::vector<int>> facets;  // each as its corners' point indices, ascending
  double joggle_m = 0;                   // how far qhull moved the points ('QJ'), else 0
  std::string messages;
};

QhullRun run_qhull(std::vector<coordT> coordinates, const char* options) {
  // qhull writes warnings and errors to a FILE; keep them for the exception's message.
  char* messages = nullptr;
  size_t messages_size = 0;
  FILE* errors = open_memstream(&messages, &messages_size);
  if (!errors) throw std::runtime_error("convex hull: cannot open a stream for qhull's messages");
  qhT state;
  qhT* qh = &state;
  qh_zero(qh, errors);
  std::string command = options;
  QhullRun run;
  run.exit_code = qh_new_qhull(qh, 3, static_cast<int>(coordinates.size() / 3), coordinates.data(),
                               /*ismalloc=*/False, command.data(), /*outfile=*/nullptr, errors);
  if (run.exit_code == 0) {
    facetT* facet;
    vertexT *vertex, **vertexp;
    FORALLfacets {
      std::vector<int> corners;
      FOREACHvertex_(facet->vertices) corners.push_back(qh_pointid(qh, vertex->point));
      std::sort(corners.begin(), corners.end());
      run.facets.push_back(std::move(corners));
    }
    if (qh->JOGGLEmax < REALmax / 2) run.joggle_m = qh->JOGGLEmax;
  }
  int still_allocated = 0, still_allocated_bytes = 0;
  qh_freeqhull(qh, !qh_ALL);
  qh_memfreeshort(qh, &still_allocated, &still_allocated_bytes);
  std::fclose(errors);
  run.messages.assign(messages, messages_size);
  std::free(messages);
  return run;
}

// The hull's facets by qhull (Barber, Dobkin & Huhdanpaa, ACM TOMS 22, 469 (1996)):
// quickhull, O(n log n) expected. Only their corners are used, never qhull's planes, so any
// triangulation of the hull will do, and the first of these that qhull completes is taken:
//  - 'Q0', the points as they are and no merging: triangles; fails on points coplanar only
//    to round-off (as on faces not aligned with the axes);
//  - 'QJ', the points joggled: triangles, taken only if qhull moved no point farther than
//    tol (it joggles by ~1e-11 of their size, ten times more after each failure);
//  - qhull's default, merging coplanar facets itself: robust, but each merge into a large
//    face costs that face's size (a 10 000-sided cylinder took 17 s, a rotated 5 000-sided
//    one 1.7 s).
// Deterministic: no option is random, and qhull seeds its joggle with a fixed default.
std::vector<std::vector<int>> qhull_facets(const std::vector<Vector3d>& points, double tol) {
  std::vector<coordT> coordinates;
  coordinates.reserve(3 * points.size());
  for (const Vector3d& p : points) coordinates.insert(coordinates.end(), {p.x(), p.y(), p.z()});
  QhullRun run = run_qhull(coordinates, "qhull Q0");
  if (run.exit_code == 0) return std::move(run.facets);
  run = run_qhull(coordinates, "qhull QJ");
  if (run.exit_code == 0 && run.joggle_m <= tol) return std::move(run.facets);
  run = run_qhull(std::move(coordinates), "qhull");
  if (run.exit_code != 0) {
    throw std::runtime_error("convex hull: qhull failed (exit code " + std::to_string(run.exit_code) +
                             "): " + run.messages);
  }
  return std::move(run.facets);
}

// A plane through three of the points with none beyond it (to tol), oriented outward.
struct SpanningPlane {
  Triple triple;
  Vector3d outward_normal;
  double offset_m;
};

// The plane through points i, j, k as the brute-force search before it tested it (so that
// the walls stay exactly what they were): none when i-j is shorter than tol, k is within tol
// of the line i-j, or points lie beyond the plane on both sides.
std::optional<SpanningPlane> spanning_plane(const Triple& t, const std::vector<Vector3d>& points,
                                            const PointTree& tree, double tol) {
  const Vector3d& pi = points[t[0]];
  const Vector3d eij = points[t[1]] - pi;
  const double lij = eij.norm();
  if (lij <= tol) return std::nullopt;
  Vector3d normal = eij.cross(points[t[2]] - pi);
  // |cross| / |eij| is the distance of k from the line ij.
  if (normal.norm() <= tol * lij) return std::nullopt;
  normal.normalize();
  const double offset = normal.dot(pi);
  // (-normal).p - (-offset) is exactly -(normal.p - offset): negation rounds nothing.
  const bool any_above = tree.any_above(normal, offset, tol);
  const bool any_below = tree.any_above(-normal, -offset, tol);
  if (any_above && any_below) return std::nullopt;
  if (!any_above && !any_below) throw_flat("all points lie in one plane");
  const Vector3d outward = any_above ? Vector3d(-normal) : normal;
  return SpanningPlane{t, outward, outward.dot(pi)};
}

// The first triple of `candidates` (ascending indices) that spans a plane; `tested`, when
// given, is one already known to span. The brute-force search met every face at its first
// such triple, and listed the faces in that order.
std::optional<SpanningPlane> first_spanning_plane(const std::vector<int>& candidates,
                                                  const std::vector<Vector3d>& points,
                                                  const PointTree& tree, double tol,
                                                  const SpanningPlane* tested = nullptr) {
  const size_t m = candidates.size();
  for (size_t a = 0; a < m; ++a)
    for (size_t b = a + 1; b < m; ++b)
      for (size_t c = b + 1; c < m; ++c) {
        const Triple t{candidates[a], candidates[b], candidates[c]};
        if (tested && t == tested->triple) return *tested;
        if (auto plane = spanning_plane(t, points, tree, tol)) return plane;
      }
  return std::nullopt;
}

struct FoundFace {
  Triple triple;  // the first triple (in index order) that spans it
  HullFace face;  // its members: every point within tol of the triple's plane
};

// Faces, each once by its triple, with the faces each point lies on.
class FaceSet {
 public:
  explicit FaceSet(int point_count) : faces_of_(point_count) {}
  const std::vector<FoundFace>& faces() const { return faces_; }
  bool has(const Triple& triple) const { return triples_.count(triple) != 0; }
  void add(FoundFace face) {
    triples_.insert(face.triple);
    for (int i : face.face.vertices) faces_of_[i].push_back(static_cast<int>(faces_.size()));
    faces_.push_back(std::move(face));
  }
  // Whether every index in `points` (any order) is a member of one face in the set.
  template <class Indices>
  bool covers(const Indices& points) const {
    for (int f : faces_of_[*points.begin()]) {
      const std::vector<int>& on = faces_[f].face.vertices;
      if (std::all_of(points.begin(), points.end(),
                      [&](int i) { return std::binary_search(on.begin(), on.end(), i); }))
        return true;
    }
    return false;
  }
  bool on_a_face(int point) const { return !faces_of_[point].empty(); }

 private:
  std::vector<FoundFace> faces_;
  std::vector<std::vector<int>> faces_of_;
  std::set<Triple> triples_;
};

// Every face that a facet's corners lead to: the face at their first spanning triple, then
// the face at the first spanning triple of its members (qhull's corners leave out the points
// inside a face or an edge, which may come first), until a triple repeats: one step, unless
// points sit at the tolerance's edge. Members, which cost a face's size, are gathered once
// per triple.
void add_faces_from(const std::vector<int>& corners, const std::vector<Vector3d>& points,
                    const PointTree& tree, double tol, FaceSet& met) {
  // A sliver facet, its corners within tol of a line, spans no plane of its own: its corners
  // lie on the faces around it (checked by the caller), as for the search.
  std::optional<SpanningPlane> plane = first_spanning_plane(corners, points, tree, tol);
  while (plane && !met.has(plane->triple)) {
    HullFace face{plane->outward_normal, plane->offset_m,
                  tree.near_plane(plane->outward_normal, plane->offset_m, tol)};
    const SpanningPlane found = *plane;
    plane = first_spanning_plane(face.vertices, points, tree, tol, &found);
    met.add(FoundFace{found.triple, std::move(face)});
  }
}

// The faces the brute-force search kept, in its order: it went through the triples in
// index order and skipped those on a face it already had, so of the faces met it kept each
// whose first triple lies on no face kept before it.
FaceSet kept_in_search_order(std::vector<FoundFace> met, int point_count) {
  std::sort(met.begin(), met.end(),
            [](const FoundFace& a, const FoundFace& b) { return a.triple < b.triple; });
  FaceSet kept(point_count);
  for (FoundFace& face : met)
    if (!kept.covers(face.triple)) kept.add(std::move(face));
  return kept;
}

// Refit a face's plane from its three best-spread vertices: the triple that first revealed
// the face may be nearly collinear, which would leave the normal needlessly imprecise.
void refit(HullFace& face, const std::vector<Vector3d>& points) {
  const Vector3d& p0 = points[face.vertices.front()];
  int far = face.vertices.front();
  for (int i : face.vertices)
    if ((points[i] - p0).squaredNorm() > (points[far] - p0).squaredNorm()) far = i;
  const Vector3d e = points[far] - p0;
  Vector3d best = Vector3d::Zero();
  for (int i : face.vertices) {
    const Vector3d n = e.cross(points[i] - p0);
    if (n.squaredNorm() > best.squaredNorm()) best = n;
  }
  if (best.dot(face.outward_normal) < 0) best = -best;
  face.outward_normal = best.normalized();
  double sum = 0;
  for (int i : face.vertices) sum += face.outward_normal.dot(points[i]);
  face.offset_m = sum / face.vertices.size();
}

}  // namespace

std::vector<HullFace> convex_hull_faces(const std::vector<Vector3d>& points) {
  const int n = static_cast<int>(points.size());
  if (n < 4) throw_flat("need at least 4 points (got " + std::to_string(n) + ")");
  const double extent = extent_of(points);
  if (!(extent > 0) || !std::isfinite(extent)) throw_flat("all points coincide or are not finite");
  const double tol = kHullRelativeTolerance * extent;
  require_volume(points, tol);

  // qhull finds the facets; the faces their corners lead to are the faces the brute-force
  // search met, found on the true points with the search's own tests, so that the walls stay
  // exactly what they were. Each query is local, so the whole costs O(n log n) plus the
  // faces' sizes, where the search cost O(n^4).
  const PointTree tree(points);
  FaceSet met(n);
  const std::vector<std::vector<int>> facets = qhull_facets(points, tol);
  for (const std::vector<int>& corners : facets)
    if (!met.covers(corners)) add_faces_from(corners, points, tree, tol, met);
  const FaceSet kept = kept_in_search_order(met.faces(), n);
  for (const std::vector<int>& corners : facets)
    for (int i : corners)
      if (!kept.on_a_face(i)) throw std::runtime_error("convex hull: a hull corner is on no face (a bug)");

  std::vector<HullFace> faces;
  faces.reserve(kept.faces().size());
  for (const FoundFace& f : kept.faces()) {
    faces.push_back(f.face);
    refit(faces.back(), points);
  }
  if (faces.size() < 4) throw_flat("the hull has fewer than 4 faces");
  return faces;
}

std::vector<int> hull_corner_indices(const std::vector<Vector3d>& points,
                                     const std::vector<HullFace>& faces) {
  const double tol = kHullRelativeTolerance * extent_of(points);
  std::vector<int> count(points.size(), 0);
  for (const HullFace& f : faces)
    for (int i : f.vertices) ++count[i];
  std::vector<int> on_three;  // on three or more faces, ascending
  std::vector<Vector3d> positions;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (count[i] < 3) continue;
    on_three.push_back(i);
    positions.push_back(points[i]);
  }
  // Keep the first of each group of copies within tol (a tree over them finds the copies).
  const PointTree tree(positions);
  std::vector<char> kept(on_three.size(), 0);
  std::vector<int> corners;
  for (size_t c = 0; c < on_three.size(); ++c) {
    bool copy = false;
    for (int other : tree.within(positions[c], tol)) copy |= other < static_cast<int>(c) && kept[other];
    if (copy) continue;
    kept[c] = 1;
    corners.push_back(on_three[c]);
  }
  return corners;
}

TriangleMesh convex_hull_mesh(const std::vector<Vector3d>& points) {
  const std::vector<HullFace> faces = convex_hull_faces(points);
  const std::vector<int> corners = hull_corner_indices(points, faces);
  std::vector<char> is_corner(points.size(), 0);
  for (int c : corners) is_corner[c] = 1;

  TriangleMesh mesh;
  mesh.vertices_m = points;
  for (const HullFace& f : faces) {
    std::vector<int> ring;
    for (int i : f.vertices)
      if (is_corner[i]) ring.push_back(i);
    // Order the corners counter-clockwise about the outward normal (u, v, n right-handed).
    Vector3d centre = Vector3d::Zero();
    for (int i : ring) centre += points[i];
    centre /= static_cast<double>(ring.size());
    const Vector3d u = (points[ring.front()] - centre).normalized();
    const Vector3d v = f.outward_normal.cross(u);
    auto angle = [&](int i) {
      const Vector3d d = points[i] - centre;
      return std::atan2(d.dot(v), d.dot(u));
    };
    std::sort(ring.begin(), ring.end(), [&](int a, int b) { return angle(a) < angle(b); });
    for (size_t k = 1; k + 1 < ring.size(); ++k)
      mesh.triangles.push_back({ring[0], ring[k], ring[k + 1]});
  }
  return mesh;
}

}  // namespace packsim
