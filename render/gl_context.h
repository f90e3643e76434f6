// GlContext: an offscreen OpenGL 3.3+ core-profile context on OSMesa (Mesa's llvmpipe
// software rasteriser), current on the calling thread while the object lives. Rendering goes
// to framebuffer objects; OSMesa's own buffer is a token 1x1 pixel.
#pragma once

#include <stdexcept>
#include <string>

namespace packsim::render {

// A failure of the OpenGL stack (no context, a shader that does not compile): an internal
// error, exit status 1.
struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class GlContext {
 public:
  // Throws RenderError when OSMesa cannot create a core-profile context.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread (another GlContext may have taken over).
  void make_current();

  // "4.5 (Core Profile) Mesa 22.3.6 | llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string description() const;

 private:
  void* context_ = nullptr;          // OSMesaContext
  unsigned char token_buffer_[4] = {};
};

// Throws RenderError naming `what` when glGetError reports an error.
void check_gl(const char* what);

}  // namespace packsim::render
