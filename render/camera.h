// Cameras of the renderer. A view is a direction (azimuth, elevation) and a projection; the
// camera is framed automatically around the scene's bounding box. Conventions (also in
// docs/rendering.md):
//   * world frame of the run: z up; azimuth from +x towards +y, elevation above the xy plane,
//     both of the direction from the scene towards the camera;
//   * image up is the projection of +z (for elevation 90: the direction away from the camera's
//     azimuth), image right = forward x up;
//   * top  = azimuth -90, elevation 90: image right = +x, image up = +y (a map of the bed);
//     side = azimuth -90, elevation 0: looking along +y, image right = +x, up = +z;
//     iso  = azimuth 135, elevation 30: through the HSP's vertical wall AMC (plane x = y);
//   * orthographic unless a field of view is given; the projected scene (container corners,
//     particles with their radius) fills the image less a margin of kFrameMargin of its size
//     on each side, centred.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/container.h"

namespace packsim::render {

inline constexpr double kFrameMargin = 0.04;  // of the projected extent, on each side

struct ViewSpec {
  std::string name = "top";   // top, side, iso, or "custom"
  double azimuth_deg = -90;
  double elevation_deg = 90;
  double fov_deg = 0;         // vertical field of view; 0 = orthographic
  double zoom = 1;            // >1 magnifies about the frame centre
};

// "top", "side", "iso" or "az=DEG,el=DEG[,fov=DEG][,zoom=X]" (any order, each once).
// Throws std::invalid_argument with a sentence saying what was expected and what was found.
ViewSpec parse_view(const std::string& text);

struct Camera {
  Eigen::Vector3d eye_m{0, 0, 1};
  Eigen::Vector3d forward{0, 0, -1};  // unit, into the scene
  Eigen::Vector3d up{0, 1, 0};        // unit, image up
  Eigen::Vector3d right{1, 0, 0};     // unit, image right
  bool orthographic = true;
  double half_height_m = 1;  // orthographic: half the image height in world units
  double fov_y_deg = 0;      // perspective
  double near_m = 0.01, far_m = 10;
  int width_px = 1, height_px = 1;

  // World -> eye (camera at the origin looking along -z, y up), OpenGL conventions.
  Eigen::Matrix4d view_matrix() const;
  // Eye -> clip, OpenGL conventions (depth -1..1).
  Eigen::Matrix4d projection_matrix() const;
  // Continuous pixel coordinates of a world point: x from the left edge, y from the top edge
  // (pixel (i, j) covers [i, i+1) x [j, j+1)).
  Eigen::Vector2d pixel_of(const Eigen::Vector3d& p_m) const;
};

// What a camera frames: points, each with a reach (a sphere's radius, 0 for a corner).
struct FrameExtent {
  std::vector<Eigen::Vector3d> points_m;
  std::vector<double> reach_m;  // one per point
};

// Frames the extent for the view at the given image size: the projected points, widened by
// their reach, fill the image less the margin.
Camera frame_camera(const ViewSpec& view, const FrameExtent& extent, int width_px, int height_px);
// Frames a box by its 8 corners.
Camera frame_camera(const ViewSpec& view, const Aabb& box_m, int width_px, int height_px);

}  // namespace packsim::render
