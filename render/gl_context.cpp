#include "render/gl_context.h"

#include "render/gl.h"

namespace packsim::render {

GlContext::GlContext() {
  // Asking for 3.3 core gets the highest core version llvmpipe offers (4.5 with Mesa 22);
  // a compatibility context would stop at 3.1 with no instancing of attributes we use.
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  OSMesaContext c = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!c) throw RenderError("OSMesa: cannot create an OpenGL 3.3 core-profile context (is libosmesa6 installed?)");
  context_ = c;
  try {
    make_current();
  } catch (const RenderError&) {
    OSMesaDestroyContext(c);
    context_ = nullptr;
    throw;
  }
}

void GlContext::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), token_buffer_, GL_UNSIGNED_BYTE, 1, 1)) {
    throw RenderError("OSMesa: cannot make the context current");
  }
}

GlContext::~GlContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

std::string GlContext::description() const {
  return std::string(reinterpret_cast<const char*>(glGetString(GL_VERSION))) + " | " +
         reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

void check_gl(const char* what) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) throw RenderError(std::string("OpenGL error ") + std::to_string(e) + " in " + what);
}

}  // namespace packsim::render
