// Point and volume queries on triangle meshes: closest point on a triangle, inside/outside by
// winding number, enclosed volume (total and below a height). Brute force over triangles:
// container meshes have hundreds to a few thousand triangles and are queried off the hot path.
#pragma once

#include <Eigen/Core>

#include "geometry/triangle_mesh.h"

namespace packsim {

// The point of triangle (a, b, c) nearest to p (Ericson, Real-Time Collision Detection,
// sec. 5.1.5); works for degenerate triangles too.
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c);

// Smallest distance from p to any triangle of `mesh`; +infinity for a mesh without triangles.
double distance_to_mesh_m(const TriangleMesh& mesh, const Eigen::Vector3d& p);

// Generalised winding number of `mesh` about p (Jacobson et al., SIGGRAPH 2013): the sum of
// the signed solid angles of the triangles over 4 pi. For a closed mesh oriented outward it
// is 1 inside and 0 outside, with no rays to graze edges or vertices; points on the surface
// give about 1/2, so is_inside() is only meaningful a little away from it.
double winding_number(const TriangleMesh& mesh, const Eigen::Vector3d& p);
bool is_inside(const TriangleMesh& closed_mesh, const Eigen::Vector3d& p);

// Volume enclosed by a closed mesh, positive when its triangles face outward (counter-
// clockwise seen from outside).
double signed_volume_m3(const TriangleMesh& closed_mesh);

// Volume of the part of a closed, outward mesh below the plane z = z_m. Exact: each triangle
// is clipped to z' <= z_m and the cone volumes are taken from a point on the cutting plane,
// so the (unbuilt) cap that closes the cut contributes nothing.
double volume_below_m3(const TriangleMesh& closed_mesh, double z_m);

// Reverses every triangle when the mesh encloses negative volume (its triangles face
// inward), so that afterwards they face outward. Returns true when it flipped.
bool orient_outward(TriangleMesh& closed_mesh);

}  // namespace packsim
