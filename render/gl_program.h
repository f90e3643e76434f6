// Compiling and linking GLSL programs, with the driver's log in the error.
#pragma once

#include <string>

namespace packsim::render {

// Links a program from vertex and fragment source (fragment may be empty: depth only).
// Throws RenderError with `name` and the compile or link log.
unsigned link_program(const std::string& name, const std::string& vertex_source, const std::string& fragment_source);

}  // namespace packsim::render
