// Renderer: draws a Scene through a Camera into an Image, offscreen (OSMesa). Spheres are
// ray-cast impostors (two triangles each, exact silhouettes at any size), cubes are instanced
// die meshes; lighting is a key light with a shadow map, a fill light, Blinn-Phong highlights
// and ambient light darkened by screen-space ambient occlusion; the container is drawn as
// translucent walls with dark edges; supersampling anti-aliases the result. The same scene,
// camera and settings give the same pixels (fixed sample patterns, integer downsampling).
// One Renderer holds one OpenGL context: create it once and reuse it for many frames.
#pragma once

#include <memory>
#include <string>

#include "render/camera.h"
#include "render/image.h"
#include "render/scene.h"

namespace packsim::render {

struct RenderSettings {
  int supersample = 2;            // render k times larger and average k x k blocks (1 = off)
  bool shadows = true;            // key-light shadow map
  bool ambient_occlusion = true;  // screen-space ambient occlusion
  Rgb background{1, 1, 1};        // white, as a paper figure
  double edge_width_px = 1.6;     // container edges, in output pixels
  Rgb edge_color{0.12f, 0.12f, 0.16f};
  Rgb wall_color{0.62f, 0.74f, 0.90f};
  double wall_opacity = 0.16;     // face-on; edge-on walls are up to 1.8 times as opaque
};

// Largest image side the renderer accepts, in output pixels times supersample (the OpenGL
// texture limit of llvmpipe is 16384).
inline constexpr int kMaxRenderSidePx = 16384;

class Renderer {
 public:
  // Creates the OpenGL context and compiles the shaders. Throws RenderError.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The camera's width_px x height_px is the output size. Throws RenderError on an OpenGL
  // failure and std::invalid_argument for a size over kMaxRenderSidePx.
  Image render(const Scene& scene, const Camera& camera, const RenderSettings& settings = {});

  std::string gl_description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace packsim::render
