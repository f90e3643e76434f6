// GLSL sources of the renderer (GLSL 3.30 core). Passes, in order: shadow map (depth from the
// key light), opaque geometry into two targets (albedo and specular, eye normal) and depth,
// screen-space ambient occlusion at output resolution and its blur, lighting (deferred: each
// visible pixel shaded once; background), then the translucent container walls and edges.
#pragma once

#include <string>

namespace packsim::render::shaders {

// `shadow_pass` builds the depth-only variant (no shading, no colour outputs).
std::string sphere_vertex();
std::string sphere_fragment(bool shadow_pass);
std::string die_vertex();
std::string die_fragment(bool shadow_pass);
std::string fullscreen_vertex();
std::string ssao_fragment();
std::string blur_fragment();
std::string lighting_fragment();
std::string wall_vertex();
std::string wall_fragment();
std::string edge_vertex();
std::string edge_fragment();

}  // namespace packsim::render::shaders
