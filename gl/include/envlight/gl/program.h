// Compiling and linking GLSL programs from embedded sources.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "envlight/gl/objects.h"

namespace envlight::gl {

struct ShaderSource {
  GLenum stage;           // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER, ...
  std::string_view code;  // full GLSL, starting with #version
  std::string name;       // for error messages, e.g. "render.vert.glsl"
};

// Compiles and links; throws Error(Runtime) naming the shader and quoting the driver's
// log and its vendor/renderer strings when compilation or linking fails.
Program linkProgram(const std::vector<ShaderSource>& stages);

// Reads back `count` elements of T from a buffer (glGetNamedBufferSubData).
template <typename T>
std::vector<T> readBuffer(GLuint buffer, std::size_t count, std::size_t offset = 0) {
  std::vector<T> out(count);
  glGetNamedBufferSubData(buffer, GLintptr(offset * sizeof(T)), GLsizeiptr(count * sizeof(T)),
                          out.data());
  return out;
}

}  // namespace envlight::gl
