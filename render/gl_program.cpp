#include "render/gl_program.h"

#include <algorithm>
#include <vector>

#include "render/gl.h"
#include "render/gl_context.h"

namespace packsim::render {

namespace {

GLuint compile(const std::string& name, GLenum kind, const std::string& source) {
  const GLuint shader = glCreateShader(kind);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::max(length, 1));
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw RenderError("shader " + name + (kind == GL_VERTEX_SHADER ? " (vertex)" : " (fragment)") +
                      " does not compile:\n" + log.data());
  }
  return shader;
}

}  // namespace

unsigned link_program(const std::string& name, const std::string& vertex_source, const std::string& fragment_source) {
  const GLuint program = glCreateProgram();
  const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex_source);
  glAttachShader(program, vs);
  GLuint fs = 0;
  if (!fragment_source.empty()) {
    fs = compile(name, GL_FRAGMENT_SHADER, fragment_source);
    glAttachShader(program, fs);
  }
  glLinkProgram(program);
  glDeleteShader(vs);
  if (fs) glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(std::max(length, 1));
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    throw RenderError("program " + name + " does not link:\n" + log.data());
  }
  return program;
}

}  // namespace packsim::render
