#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "render/die_model.h"
#include "render/gl.h"
#include "render/gl_context.h"
#include "render/gl_program.h"
#include "render/shaders.h"

namespace packsim::render {

namespace {

using Mat4f = Eigen::Matrix4f;

// Key light from the upper left, in front of the image plane, fixed to the camera so every
// view is lit the same way; a weak fill light from the lower right lifts the shadowed side.
const Eigen::Vector3d kKeyDirEye = Eigen::Vector3d(-0.45, 0.55, 0.70).normalized();
const Eigen::Vector3d kFillDirEye = Eigen::Vector3d(0.55, -0.35, 0.75).normalized();

constexpr int kAoSamples = 16;
constexpr double kAoRadiusSizes = 0.5;  // occlusion radius, in particle sizes

// A small LCG: the AO kernel must be the same on every run and machine.
struct Lcg {
  std::uint64_t state = 0x2545F4914F6CDD1DULL;
  double next() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  }
};

Eigen::Matrix4d translation(const Eigen::Vector3d& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 3) = t;
  return m;
}

void set_mat4(GLuint program, const char* name, const Eigen::Matrix4d& m) {
  const Mat4f f = m.cast<float>();  // column-major, as OpenGL wants
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, f.data());
}
void set_vec3(GLuint program, const char* name, const Eigen::Vector3d& v) {
  glUniform3f(glGetUniformLocation(program, name), float(v.x()), float(v.y()), float(v.z()));
}
void set_rgb(GLuint program, const char* name, const Rgb& c) { glUniform3f(glGetUniformLocation(program, name), c.r, c.g, c.b); }
void set_float(GLuint program, const char* name, double x) { glUniform1f(glGetUniformLocation(program, name), float(x)); }
void set_int(GLuint program, const char* name, int x) { glUniform1i(glGetUniformLocation(program, name), x); }

GLuint make_texture(GLenum internal_format, int w, int h, GLenum format, GLenum type, GLenum filter) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, internal_format, w, h, 0, format, type, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

void check_framebuffer(const char* what) {
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError(std::string("OpenGL framebuffer for ") + what + " is incomplete");
  }
}

// Render targets of one image size.
struct Targets {
  int width = 0, height = 0, step = 1;  // full resolution, and full pixels per occlusion pixel
  GLuint albedo = 0, normal = 0, depth = 0, ao = 0, ao_blur = 0, final_color = 0;
  GLuint geometry_fbo = 0, ao_fbo = 0, blur_fbo = 0, final_fbo = 0;

  void release() {
    const GLuint textures[] = {albedo, normal, depth, ao, ao_blur, final_color};
    glDeleteTextures(6, textures);
    const GLuint fbos[] = {geometry_fbo, ao_fbo, blur_fbo, final_fbo};
    glDeleteFramebuffers(4, fbos);
    *this = Targets{};
  }

  void create(int w, int h, int k) {
    width = w;
    height = h;
    step = k;
    albedo = make_texture(GL_RGBA8, w, h, GL_RGBA, GL_UNSIGNED_BYTE, GL_NEAREST);
    normal = make_texture(GL_RGBA16F, w, h, GL_RGBA, GL_FLOAT, GL_NEAREST);
    depth = make_texture(GL_DEPTH_COMPONENT32F, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, GL_NEAREST);
    ao = make_texture(GL_R8, w / k, h / k, GL_RED, GL_UNSIGNED_BYTE, GL_NEAREST);
    ao_blur = make_texture(GL_R8, w / k, h / k, GL_RED, GL_UNSIGNED_BYTE, GL_LINEAR);
    final_color = make_texture(GL_RGBA8, w, h, GL_RGBA, GL_UNSIGNED_BYTE, GL_NEAREST);

    glGenFramebuffers(1, &geometry_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, geometry_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, albedo, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, normal, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
    const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, buffers);
    check_framebuffer("the geometry pass");

    glGenFramebuffers(1, &ao_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, ao_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, ao, 0);
    check_framebuffer("ambient occlusion");
    glGenFramebuffers(1, &blur_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, blur_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, ao_blur, 0);
    check_framebuffer("the occlusion blur");
    // The final image shares the geometry pass's depth, so walls and edges hide behind particles.
    glGenFramebuffers(1, &final_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, final_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, final_color, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
    check_framebuffer("the final image");
  }
};

struct ShadowMap {
  int size = 0;
  GLuint depth = 0, fbo = 0;
  void create(int s) {
    if (fbo) {
      glDeleteTextures(1, &depth);
      glDeleteFramebuffers(1, &fbo);
    }
    size = s;
    depth = make_texture(GL_DEPTH_COMPONENT32F, s, s, GL_DEPTH_COMPONENT, GL_FLOAT, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    check_framebuffer("the shadow map");
  }
};

}  // namespace

struct Renderer::Impl {
  GlContext context;
  GLuint sphere = 0, sphere_shadow = 0, die = 0, die_shadow = 0, ssao = 0, blur = 0, lighting = 0, wall = 0,
         edge = 0;
  GLuint empty_vao = 0;
  GLuint sphere_vao = 0, sphere_vbo = 0;
  GLuint die_vao = 0, die_mesh_vbo = 0, die_index_ebo = 0, die_instance_vbo = 0;
  GLsizei die_index_count = 0;
  double die_rounding = -1;
  GLuint wall_vao = 0, wall_vbo = 0;
  GLuint edge_vao = 0, edge_vbo = 0;
  Targets targets;
  ShadowMap shadow;
  std::array<Eigen::Vector3f, kAoSamples> ao_kernel;
  std::array<Eigen::Vector3f, 16> ao_rotation;

  Impl() {
    sphere = link_program("sphere", shaders::sphere_vertex(), shaders::sphere_fragment(false));
    sphere_shadow = link_program("sphere shadow", shaders::sphere_vertex(), shaders::sphere_fragment(true));
    die = link_program("die", shaders::die_vertex(), shaders::die_fragment(false));
    die_shadow = link_program("die shadow", shaders::die_vertex(), shaders::die_fragment(true));
    ssao = link_program("ssao", shaders::fullscreen_vertex(), shaders::ssao_fragment());
    blur = link_program("blur", shaders::fullscreen_vertex(), shaders::blur_fragment());
    lighting = link_program("lighting", shaders::fullscreen_vertex(), shaders::lighting_fragment());
    wall = link_program("wall", shaders::wall_vertex(), shaders::wall_fragment());
    edge = link_program("edge", shaders::edge_vertex(), shaders::edge_fragment());
    glGenVertexArrays(1, &empty_vao);
    make_sphere_vao();
    make_die_vao();
    make_wall_vao();
    make_edge_vao();
    make_ao_samples();
    check_gl("renderer setup");
  }

  void make_sphere_vao() {
    glGenVertexArrays(1, &sphere_vao);
    glGenBuffers(1, &sphere_vbo);
    glBindVertexArray(sphere_vao);
    glBindBuffer(GL_ARRAY_BUFFER, sphere_vbo);
    const GLsizei stride = 7 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(0));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(4 * sizeof(float)));
    for (GLuint a = 0; a < 3; ++a) glVertexAttribDivisor(a, 1);
  }

  void make_die_vao() {
    glGenVertexArrays(1, &die_vao);
    glGenBuffers(1, &die_mesh_vbo);
    glGenBuffers(1, &die_index_ebo);
    glGenBuffers(1, &die_instance_vbo);
    glBindVertexArray(die_vao);
    glBindBuffer(GL_ARRAY_BUFFER, die_mesh_vbo);
    const GLsizei mesh_stride = 7 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, mesh_stride, reinterpret_cast<void*>(0));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, mesh_stride, reinterpret_cast<void*>(3 * sizeof(float)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, mesh_stride, reinterpret_cast<void*>(6 * sizeof(float)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, die_index_ebo);
    glBindBuffer(GL_ARRAY_BUFFER, die_instance_vbo);
    const GLsizei stride = 13 * sizeof(float);
    const int sizes[] = {3, 4, 3, 3};
    int offset = 0;
    for (GLuint a = 3; a < 7; ++a) {
      glEnableVertexAttribArray(a);
      glVertexAttribPointer(a, sizes[a - 3], GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offset * sizeof(float)));
      glVertexAttribDivisor(a, 1);
      offset += sizes[a - 3];
    }
  }

  void upload_die_model(double rounding) {
    if (rounding == die_rounding) return;
    const DieModel model = make_die_model(rounding);
    std::vector<float> v;
    v.reserve(model.vertices.size() * 7);
    for (const DieVertex& d : model.vertices) {
      v.insert(v.end(), {d.position.x(), d.position.y(), d.position.z(), d.normal.x(), d.normal.y(), d.normal.z(), d.pip});
    }
    glBindVertexArray(die_vao);
    glBindBuffer(GL_ARRAY_BUFFER, die_mesh_vbo);
    glBufferData(GL_ARRAY_BUFFER, v.size() * sizeof(float), v.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, die_index_ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, model.indices.size() * sizeof(unsigned), model.indices.data(), GL_STATIC_DRAW);
    die_index_count = static_cast<GLsizei>(model.indices.size());
    die_rounding = rounding;
  }

  void make_wall_vao() {
    glGenVertexArrays(1, &wall_vao);
    glGenBuffers(1, &wall_vbo);
    glBindVertexArray(wall_vao);
    glBindBuffer(GL_ARRAY_BUFFER, wall_vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(0));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  }

  void make_edge_vao() {
    glGenVertexArrays(1, &edge_vao);
    glGenBuffers(1, &edge_vbo);
    glBindVertexArray(edge_vao);
    glBindBuffer(GL_ARRAY_BUFFER, edge_vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(0));
    glVertexAttribDivisor(0, 1);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glVertexAttribDivisor(1, 1);
  }

  void make_ao_samples() {
    Lcg rng;
    for (int i = 0; i < kAoSamples; ++i) {
      Eigen::Vector3d v;
      do {
        v = Eigen::Vector3d(2 * rng.next() - 1, 2 * rng.next() - 1, rng.next());
      } while (v.squaredNorm() > 1 || v.squaredNorm() < 1e-4);
      v.normalize();
      // More samples near the surface point, where occluders matter most.
      const double s = double(i + 1) / kAoSamples;
      ao_kernel[i] = (v * (0.15 + 0.85 * s * s)).cast<float>();
    }
    for (int i = 0; i < 16; ++i) {
      const double a = 2 * 3.14159265358979323846 * rng.next();
      ao_rotation[i] = Eigen::Vector3f(float(std::cos(a)), float(std::sin(a)), 0.0f);
    }
  }

  // Uploads the scene relative to `origin` (float precision is relative to the scene, not the
  // world frame).
  void upload_scene(const Scene& scene, const Eigen::Vector3d& origin) {
    std::vector<float> s;
    s.reserve(scene.spheres.size() * 7);
    for (const SphereInstance& p : scene.spheres) {
      const Eigen::Vector3d c = p.centre_m - origin;
      s.insert(s.end(), {float(c.x()), float(c.y()), float(c.z()), float(p.radius_m), p.color.r, p.color.g, p.color.b});
    }
    glBindBuffer(GL_ARRAY_BUFFER, sphere_vbo);
    glBufferData(GL_ARRAY_BUFFER, s.size() * sizeof(float), s.data(), GL_STREAM_DRAW);

    std::vector<float> d;
    d.reserve(scene.dice.size() * 13);
    for (const DieInstance& p : scene.dice) {
      const Eigen::Vector3d c = p.centre_m - origin;
      const Eigen::Vector4d q = p.orientation.coeffs();  // x, y, z, w
      const Eigen::Vector3d e = 2 * p.half_extents_m;
      d.insert(d.end(), {float(c.x()), float(c.y()), float(c.z()), float(q[0]), float(q[1]), float(q[2]), float(q[3]),
                         float(e.x()), float(e.y()), float(e.z()), p.color.r, p.color.g, p.color.b});
    }
    glBindBuffer(GL_ARRAY_BUFFER, die_instance_vbo);
    glBufferData(GL_ARRAY_BUFFER, d.size() * sizeof(float), d.data(), GL_STREAM_DRAW);
    if (!scene.dice.empty()) upload_die_model(scene.die_rounding);

    std::vector<float> w, e;
    if (scene.container) {
      const TriangleMesh& m = scene.container->walls;
      for (const auto& t : m.triangles) {
        const Eigen::Vector3d n =
            (m.vertices_m[t[1]] - m.vertices_m[t[0]]).cross(m.vertices_m[t[2]] - m.vertices_m[t[0]]).normalized();
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector3d p = m.vertices_m[t[k]] - origin;
          w.insert(w.end(), {float(p.x()), float(p.y()), float(p.z()), float(n.x()), float(n.y()), float(n.z())});
        }
      }
      for (const auto& seg : scene.container->edges_m) {
        const Eigen::Vector3d a = seg[0] - origin, b = seg[1] - origin;
        e.insert(e.end(), {float(a.x()), float(a.y()), float(a.z()), float(b.x()), float(b.y()), float(b.z())});
      }
    }
    glBindBuffer(GL_ARRAY_BUFFER, wall_vbo);
    glBufferData(GL_ARRAY_BUFFER, w.size() * sizeof(float), w.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, edge_vbo);
    glBufferData(GL_ARRAY_BUFFER, e.size() * sizeof(float), e.data(), GL_STREAM_DRAW);
  }

  void draw_particles(GLuint sphere_program, GLuint die_program, const Scene& scene) {
    if (!scene.spheres.empty()) {
      glUseProgram(sphere_program);
      glBindVertexArray(sphere_vao);
      glDrawArraysInstanced(GL_TRIANGLES, 0, 6, static_cast<GLsizei>(scene.spheres.size()));
    }
    if (!scene.dice.empty()) {
      glUseProgram(die_program);
      glBindVertexArray(die_vao);
      glDrawElementsInstanced(GL_TRIANGLES, die_index_count, GL_UNSIGNED_INT, nullptr,
                              static_cast<GLsizei>(scene.dice.size()));
    }
  }

  void set_camera(GLuint program, const Eigen::Matrix4d& view, const Eigen::Matrix4d& proj, bool ortho) {
    glUseProgram(program);
    set_mat4(program, "u_view", view);
    set_mat4(program, "u_proj", proj);
    set_int(program, "u_ortho", ortho ? 1 : 0);
  }

  Image render(const Scene& scene, const Camera& output_camera, const RenderSettings& settings) {
    context.make_current();
    const bool timing = std::getenv("PACKSIM_RENDER_TIMING") != nullptr;
    auto t0 = std::chrono::steady_clock::now();
    auto lap = [&](const char* what) {
      if (!timing) return;
      glFinish();
      const auto t1 = std::chrono::steady_clock::now();
      std::fprintf(stderr, "  %-12s %7.1f ms\n", what, std::chrono::duration<double, std::milli>(t1 - t0).count());
      t0 = t1;
    };
    const int k = std::max(1, settings.supersample);
    const int w = output_camera.width_px * k, h = output_camera.height_px * k;
    if (output_camera.width_px < 1 || output_camera.height_px < 1 || w > kMaxRenderSidePx || h > kMaxRenderSidePx) {
      throw std::invalid_argument("image size times supersampling must be 1 ... " + std::to_string(kMaxRenderSidePx) +
                                  " pixels a side (got " + std::to_string(w) + " x " + std::to_string(h) + ")");
    }
    if (targets.width != w || targets.height != h || targets.step != k) {
      targets.release();
      targets.create(w, h, k);
    }
    Camera camera = output_camera;
    camera.width_px = w;
    camera.height_px = h;
    const Eigen::Vector3d origin = 0.5 * (scene.bounds_m.lo + scene.bounds_m.hi);
    const Eigen::Matrix4d view = camera.view_matrix() * translation(origin);
    const Eigen::Matrix4d proj = camera.projection_matrix();
    const bool ortho = camera.orthographic;
    lap("targets");
    upload_scene(scene, origin);
    lap("upload");
    const bool any_particles = !scene.spheres.empty() || !scene.dice.empty();

    // Light frame: an orthographic camera along the key light, around the scene's sphere.
    const Eigen::Matrix3d eye_to_world = camera.view_matrix().block<3, 3>(0, 0).transpose();
    const Eigen::Vector3d key_world = eye_to_world * kKeyDirEye;
    const double radius = std::max(0.5 * (scene.bounds_m.hi - scene.bounds_m.lo).norm(), 1e-9);
    Camera light;
    light.forward = -key_world;
    const Eigen::Vector3d helper = std::abs(key_world.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    light.up = (helper - light.forward * helper.dot(light.forward)).normalized();
    light.right = light.forward.cross(light.up);
    light.eye_m = origin + 2 * radius * key_world;
    light.orthographic = true;
    light.half_height_m = radius;
    light.near_m = radius;
    light.far_m = 3 * radius;
    const Eigen::Matrix4d light_view = light.view_matrix() * translation(origin);
    const Eigen::Matrix4d light_proj = light.projection_matrix();
    // Sized by the output, not the supersampled image: PCF already softens the edge over
    // several output pixels, and a 4096^2 map costs 0.1 s more per frame on llvmpipe.
    const int shadow_size = std::max(output_camera.width_px, output_camera.height_px) > 2048 ? 4096 : 2048;
    const bool shadows = settings.shadows && any_particles;

    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);

    // 1. Shadow map: depth of the particles seen from the key light.
    if (shadows) {
      if (shadow.size != shadow_size) shadow.create(shadow_size);
      glBindFramebuffer(GL_FRAMEBUFFER, shadow.fbo);
      glViewport(0, 0, shadow_size, shadow_size);
      glClear(GL_DEPTH_BUFFER_BIT);
      set_camera(sphere_shadow, light_view, light_proj, true);
      set_camera(die_shadow, light_view, light_proj, true);
      draw_particles(sphere_shadow, die_shadow, scene);
    }

    lap("shadow");
    // 2. Geometry: albedo, normals and depth of the opaque particles.
    glBindFramebuffer(GL_FRAMEBUFFER, targets.geometry_fbo);
    glViewport(0, 0, w, h);
    const float zero[4] = {0, 0, 0, 0};
    glClearBufferfv(GL_COLOR, 0, zero);
    glClearBufferfv(GL_COLOR, 1, zero);
    glClear(GL_DEPTH_BUFFER_BIT);
    set_camera(sphere, view, proj, ortho);
    set_camera(die, view, proj, ortho);
    draw_particles(sphere, die, scene);
    lap("geometry");

    // 3. Ambient occlusion at output resolution, and its blur.
    glDisable(GL_DEPTH_TEST);
    glBindVertexArray(empty_vao);
    const bool use_ao = settings.ambient_occlusion && any_particles && scene.particle_size_m > 0;
    if (use_ao) {
      glBindFramebuffer(GL_FRAMEBUFFER, targets.ao_fbo);
      glViewport(0, 0, w / k, h / k);
      glUseProgram(ssao);
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, targets.depth);
      glActiveTexture(GL_TEXTURE1);
      glBindTexture(GL_TEXTURE_2D, targets.normal);
      set_int(ssao, "u_depth", 0);
      set_int(ssao, "u_normal", 1);
      set_int(ssao, "u_step", k);
      set_mat4(ssao, "u_proj", proj);
      set_mat4(ssao, "u_inv_proj", proj.inverse());
      glUniform2f(glGetUniformLocation(ssao, "u_size"), float(w), float(h));
      glUniform3fv(glGetUniformLocation(ssao, "u_kernel"), kAoSamples, ao_kernel[0].data());
      glUniform3fv(glGetUniformLocation(ssao, "u_rotation"), 16, ao_rotation[0].data());
      set_float(ssao, "u_radius", kAoRadiusSizes * scene.particle_size_m);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glBindFramebuffer(GL_FRAMEBUFFER, targets.blur_fbo);
      glUseProgram(blur);
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, targets.ao);
      set_int(blur, "u_ao", 0);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glViewport(0, 0, w, h);
    }
    lap("ao");

    // 4. Lighting of every visible pixel; background where nothing was drawn.
    glBindFramebuffer(GL_FRAMEBUFFER, targets.final_fbo);
    glUseProgram(lighting);
    const GLuint inputs[] = {targets.depth, targets.albedo, targets.normal, targets.ao_blur, shadows ? shadow.depth : 0};
    const char* names[] = {"u_depth", "u_albedo", "u_normal", "u_ao", "u_shadow_map"};
    for (int i = 0; i < 5; ++i) {
      glActiveTexture(GL_TEXTURE0 + i);
      glBindTexture(GL_TEXTURE_2D, inputs[i]);
      set_int(lighting, names[i], i);
    }
    // Map [-1, 1] clip coordinates of the light onto [0, 1] texture coordinates and depth.
    Eigen::Matrix4d to_unit = Eigen::Matrix4d::Identity() * 0.5;
    to_unit(3, 3) = 1;
    to_unit.block<3, 1>(0, 3) = Eigen::Vector3d::Constant(0.5);
    const double texel_m = 2 * radius / shadow_size;
    set_int(lighting, "u_use_ao", use_ao ? 1 : 0);
    set_rgb(lighting, "u_background", settings.background);
    set_mat4(lighting, "u_inv_proj", proj.inverse());
    glUniform2f(glGetUniformLocation(lighting, "u_size"), float(w), float(h));
    set_int(lighting, "u_ortho", ortho ? 1 : 0);
    set_vec3(lighting, "u_key_dir", kKeyDirEye);
    set_vec3(lighting, "u_fill_dir", kFillDirEye);
    set_int(lighting, "u_shadows", shadows ? 1 : 0);
    set_mat4(lighting, "u_eye_to_shadow", to_unit * light_proj * light_view * view.inverse());
    set_float(lighting, "u_shadow_texel", 1.0 / shadow_size);
    set_float(lighting, "u_normal_offset", 1.5 * texel_m);
    // Half a texel of slope, in map depth (the map spans 2 radius of depth).
    set_float(lighting, "u_shadow_bias", 0.5 * texel_m / (2 * radius));
    glDepthMask(GL_FALSE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glActiveTexture(GL_TEXTURE0);
    lap("lighting");

    // 5. Walls: translucent, depth-tested against the particles, far side first.
    glEnable(GL_DEPTH_TEST);
    // Simulated particles rest on the walls, overlapping them by a hair; without the lift
    // their contact spots would poke through the tint. 5 % of a size hides far deeper overlaps.
    const double lift_m = 0.05 * (scene.particle_size_m > 0 ? scene.particle_size_m : 1e-3 * radius);
    if (scene.container) {
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glUseProgram(wall);
      set_mat4(wall, "u_view", view);
      set_mat4(wall, "u_proj", proj);
      set_rgb(wall, "u_color", settings.wall_color);
      set_float(wall, "u_opacity", settings.wall_opacity);
      set_vec3(wall, "u_key_dir", kKeyDirEye);
      set_int(wall, "u_ortho", ortho ? 1 : 0);
      set_float(wall, "u_lift", lift_m);
      glBindVertexArray(wall_vao);
      glEnable(GL_CULL_FACE);
      const GLsizei count = static_cast<GLsizei>(scene.container->walls.triangles.size() * 3);
      for (GLenum cull : {GL_FRONT, GL_BACK}) {
        glCullFace(cull);
        glDrawArrays(GL_TRIANGLES, 0, count);
      }
      glDisable(GL_CULL_FACE);
      glDisable(GL_BLEND);

      // 6. Edges.
      glUseProgram(edge);
      set_mat4(edge, "u_view", view);
      set_mat4(edge, "u_proj", proj);
      glUniform2f(glGetUniformLocation(edge, "u_size"), float(w), float(h));
      set_float(edge, "u_width_px", settings.edge_width_px * k);
      set_int(edge, "u_ortho", ortho ? 1 : 0);
      set_float(edge, "u_lift", lift_m);
      set_rgb(edge, "u_color", settings.edge_color);
      glBindVertexArray(edge_vao);
      glDrawArraysInstanced(GL_TRIANGLES, 0, 6, static_cast<GLsizei>(scene.container->edges_m.size()));
    }
    glDepthMask(GL_TRUE);

    lap("walls+edges");
    // 7. Read back (OpenGL's rows run bottom-up) and average the supersamples.
    std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    check_gl("rendering a frame");
    Image big(w, h);
    for (int y = 0; y < h; ++y) {
      const std::uint8_t* src = &rgba[std::size_t(h - 1 - y) * w * 4];
      std::uint8_t* dst = big.at(0, y);
      for (int x = 0; x < w; ++x, src += 4, dst += 3) {
        dst[0] = src[0];
        dst[1] = src[1];
        dst[2] = src[2];
      }
    }
    lap("readback");
    Image small = downsample(big, k);
    lap("downsample");
    return small;
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

Image Renderer::render(const Scene& scene, const Camera& camera, const RenderSettings& settings) {
  return impl_->render(scene, camera, settings);
}

std::string Renderer::gl_description() const { return impl_->context.description(); }

}  // namespace packsim::render
