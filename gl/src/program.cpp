#include "envlight/gl/program.h"

#include <algorithm>

#include "envlight/core/error.h"

namespace envlight::gl {

namespace {
std::string driverStrings() {
  const auto* vendor = reinterpret_cast<const char*>(glGetString(GL_VENDOR));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string(" [driver: ") + (vendor ? vendor : "?") + ", " + (renderer ? renderer : "?") +
         "]";
}
// The info log of a shader or program (glGetShaderiv/InfoLog or the Program pair).
template <typename GetIv, typename GetLog>
std::string infoLog(GLuint object, GetIv getIv, GetLog getLog) {
  GLint length = 0;
  getIv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::size_t(std::max(length, 1)), '\0');
  getLog(object, length, nullptr, log.data());
  return log.c_str();
}
}  // namespace

Program linkProgram(const std::vector<ShaderSource>& stages) {
  Program program;
  std::vector<Shader> shaders;
  std::string names;
  for (const ShaderSource& s : stages) {
    Shader shader(s.stage);
    const GLchar* code = s.code.data();
    const auto length = GLint(s.code.size());
    glShaderSource(shader, 1, &code, &length);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      throwRuntimeError(
          s.name, "shader does not compile: " + infoLog(shader, glGetShaderiv, glGetShaderInfoLog) +
                      driverStrings());
    }
    glAttachShader(program, shader);
    names += (names.empty() ? "" : " + ") + s.name;
    shaders.push_back(std::move(shader));
  }
  glLinkProgram(program);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    throwRuntimeError(
        names, "program does not link: " + infoLog(program, glGetProgramiv, glGetProgramInfoLog) +
                   driverStrings());
  }
  for (const Shader& s : shaders) glDetachShader(program, s);
  return program;
}

}  // namespace envlight::gl
