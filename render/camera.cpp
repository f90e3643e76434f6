#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>


namespace packsim::render {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180;

const char* kViewGrammar = "top, side, iso or az=DEG,el=DEG[,fov=DEG][,zoom=X]";

[[noreturn]] void bad_view(const std::string& text, const std::string& why) {
  throw std::invalid_argument("--view: expected " + std::string(kViewGrammar) + " (got '" + text + "'" +
                              (why.empty() ? "" : ": " + why) + ")");
}

double parse_number(const std::string& text, const std::string& key, const std::string& value) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size() || !std::isfinite(x)) bad_view(text, key + " is not a number");
  return x;
}

}  // namespace

ViewSpec parse_view(const std::string& text) {
  ViewSpec v;
  if (text == "top") return v;
  if (text == "side") {
    v.name = "side";
    v.elevation_deg = 0;
    return v;
  }
  if (text == "iso") {
    v.name = "iso";
    v.azimuth_deg = 135;
    v.elevation_deg = 30;
    return v;
  }
  v.name = "custom";
  bool has_az = false, has_el = false, has_fov = false, has_zoom = false;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) bad_view(text, "'" + item + "' is not KEY=VALUE");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    auto once = [&](bool& seen) {
      if (seen) bad_view(text, key + " given twice");
      seen = true;
    };
    if (key == "az") {
      once(has_az);
      v.azimuth_deg = parse_number(text, key, value);
    } else if (key == "el") {
      once(has_el);
      v.elevation_deg = parse_number(text, key, value);
      if (std::abs(v.elevation_deg) > 90) bad_view(text, "el must be within -90 ... 90 degrees");
    } else if (key == "fov") {
      once(has_fov);
      v.fov_deg = parse_number(text, key, value);
      if (!(v.fov_deg > 0 && v.fov_deg < 170)) bad_view(text, "fov must be > 0 and < 170 degrees");
    } else if (key == "zoom") {
      once(has_zoom);
      v.zoom = parse_number(text, key, value);
      if (!(v.zoom > 0)) bad_view(text, "zoom must be > 0");
    } else {
      bad_view(text, "unknown key '" + key + "'");
    }
  }
  if (!has_az || !has_el) bad_view(text, "az and el are both needed");
  return v;
}

Eigen::Matrix4d Camera::view_matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = right.transpose();
  m.block<1, 3>(1, 0) = up.transpose();
  m.block<1, 3>(2, 0) = -forward.transpose();
  m(0, 3) = -right.dot(eye_m);
  m(1, 3) = -up.dot(eye_m);
  m(2, 3) = forward.dot(eye_m);
  return m;
}

Eigen::Matrix4d Camera::projection_matrix() const {
  const double aspect = double(width_px) / height_px;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  if (orthographic) {
    const double t = half_height_m, r = half_height_m * aspect;
    p(0, 0) = 1 / r;
    p(1, 1) = 1 / t;
    p(2, 2) = -2 / (far_m - near_m);
    p(2, 3) = -(far_m + near_m) / (far_m - near_m);
    p(3, 3) = 1;
  } else {
    const double f = 1 / std::tan(0.5 * fov_y_deg * kDegToRad);
    p(0, 0) = f / aspect;
    p(1, 1) = f;
    p(2, 2) = -(far_m + near_m) / (far_m - near_m);
    p(2, 3) = -2 * far_m * near_m / (far_m - near_m);
    p(3, 2) = -1;
  }
  return p;
}

Eigen::Vector2d Camera::pixel_of(const Eigen::Vector3d& p_m) const {
  const Eigen::Vector4d clip = projection_matrix() * view_matrix() * p_m.homogeneous();
  const double x_ndc = clip.x() / clip.w(), y_ndc = clip.y() / clip.w();
  return {0.5 * (x_ndc + 1) * width_px, 0.5 * (1 - y_ndc) * height_px};
}

Camera frame_camera(const ViewSpec& view, const Aabb& box_m, int width_px, int height_px) {
  FrameExtent e;
  for (int i = 0; i < 8; ++i) {
    e.points_m.emplace_back(i & 1 ? box_m.hi.x() : box_m.lo.x(), i & 2 ? box_m.hi.y() : box_m.lo.y(),
                            i & 4 ? box_m.hi.z() : box_m.lo.z());
    e.reach_m.push_back(0);
  }
  return frame_camera(view, e, width_px, height_px);
}

Camera frame_camera(const ViewSpec& view, const FrameExtent& extent, int width_px, int height_px) {
  Camera c;
  c.width_px = width_px;
  c.height_px = height_px;
  const double az = view.azimuth_deg * kDegToRad, el = view.elevation_deg * kDegToRad;
  const Eigen::Vector3d towards_camera(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  c.forward = -towards_camera;
  // d(towards_camera)/d(el): the projection of +z, and its limit at el = +-90 degrees.
  c.up = Eigen::Vector3d(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el));
  c.right = c.forward.cross(c.up);

  // The extent in the camera's axes, about the middle of its bounding box.
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lo(inf, inf, inf), hi = -lo;
  for (std::size_t i = 0; i < extent.points_m.size(); ++i) {
    lo = lo.cwiseMin(extent.points_m[i] - Eigen::Vector3d::Constant(extent.reach_m[i]));
    hi = hi.cwiseMax(extent.points_m[i] + Eigen::Vector3d::Constant(extent.reach_m[i]));
  }
  if (extent.points_m.empty()) lo = hi = Eigen::Vector3d::Zero();
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  const double radius = std::max(0.5 * (hi - lo).norm(), 1e-9);
  double u_lo = inf, u_hi = -inf, v_lo = inf, v_hi = -inf;
  double front = 0;  // how far the scene reaches from its centre towards the camera
  for (std::size_t i = 0; i < extent.points_m.size(); ++i) {
    const Eigen::Vector3d q = extent.points_m[i] - centre;
    const double r = extent.reach_m[i];
    u_lo = std::min(u_lo, q.dot(c.right) - r);
    u_hi = std::max(u_hi, q.dot(c.right) + r);
    v_lo = std::min(v_lo, q.dot(c.up) - r);
    v_hi = std::max(v_hi, q.dot(c.up) + r);
    front = std::max(front, -q.dot(c.forward) + r);
  }
  if (extent.points_m.empty()) u_lo = u_hi = v_lo = v_hi = 0;
  // A flat extent (one sphere seen from the top) still needs a frame: at least 1e-9 m across.
  const double width = std::max(u_hi - u_lo, 1e-9), height = std::max(v_hi - v_lo, 1e-9);
  const double aspect = double(width_px) / height_px;
  const double half_height = 0.5 * std::max(height, width / aspect) * (1 + 2 * kFrameMargin) / view.zoom;
  const Eigen::Vector3d frame_centre = centre + 0.5 * (u_lo + u_hi) * c.right + 0.5 * (v_lo + v_hi) * c.up;

  if (view.fov_deg <= 0) {
    c.orthographic = true;
    c.half_height_m = half_height;
    c.eye_m = frame_centre - 2 * radius * c.forward;
    c.near_m = radius;
    c.far_m = 3 * radius;
  } else {
    // Far enough that the frame's half height subtends half the field of view at the depth
    // of the box's nearest corner, and never inside the bounding sphere.
    c.orthographic = false;
    c.fov_y_deg = view.fov_deg;
    const double distance =
        std::max(half_height / std::tan(0.5 * view.fov_deg * kDegToRad) + front, 1.01 * radius);
    c.eye_m = frame_centre - distance * c.forward;
    c.near_m = std::max(distance - 2 * radius, 1e-3 * distance);
    c.far_m = distance + 2 * radius;
  }
  return c;
}

}  // namespace packsim::render
