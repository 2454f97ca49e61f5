// RAII owners for OpenGL objects (created with the GL 4.5 direct-state-access calls).
// Each owns one name, is movable, not copyable, and deletes its name on destruction.
// They must be destroyed while their context is current.
#pragma once

#include <epoxy/gl.h>

#include <utility>

namespace envlight::gl {

template <typename Traits>
class Object {
 public:
  Object() : name_(Traits::create()) {}
  explicit Object(GLenum target) : name_(Traits::create(target)) {}
  ~Object() { reset(); }
  Object(Object&& o) noexcept : name_(std::exchange(o.name_, 0)) {}
  Object& operator=(Object&& o) noexcept {
    if (this != &o) {
      reset();
      name_ = std::exchange(o.name_, 0);
    }
    return *this;
  }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;

  GLuint name() const { return name_; }
  operator GLuint() const { return name_; }

 private:
  void reset() {
    if (name_) Traits::destroy(name_);
    name_ = 0;
  }
  GLuint name_ = 0;
};

namespace traits {
struct Buffer {
  static GLuint create() {
    GLuint n;
    glCreateBuffers(1, &n);
    return n;
  }
  static void destroy(GLuint n) { glDeleteBuffers(1, &n); }
};
struct Texture {
  static GLuint create(GLenum target) {
    GLuint n;
    glCreateTextures(target, 1, &n);
    return n;
  }
  static void destroy(GLuint n) { glDeleteTextures(1, &n); }
};
struct Framebuffer {
  static GLuint create() {
    GLuint n;
    glCreateFramebuffers(1, &n);
    return n;
  }
  static void destroy(GLuint n) { glDeleteFramebuffers(1, &n); }
};
struct Renderbuffer {
  static GLuint create() {
    GLuint n;
    glCreateRenderbuffers(1, &n);
    return n;
  }
  static void destroy(GLuint n) { glDeleteRenderbuffers(1, &n); }
};
struct VertexArray {
  static GLuint create() {
    GLuint n;
    glCreateVertexArrays(1, &n);
    return n;
  }
  static void destroy(GLuint n) { glDeleteVertexArrays(1, &n); }
};
struct Query {
  static GLuint create(GLenum target) {
    GLuint n;
    glCreateQueries(target, 1, &n);
    return n;
  }
  static void destroy(GLuint n) { glDeleteQueries(1, &n); }
};
struct Program {
  static GLuint create() { return glCreateProgram(); }
  static void destroy(GLuint n) { glDeleteProgram(n); }
};
struct Shader {
  static GLuint create(GLenum type) { return glCreateShader(type); }
  static void destroy(GLuint n) { glDeleteShader(n); }
};
}  // namespace traits

using Buffer = Object<traits::Buffer>;
using Texture = Object<traits::Texture>;
using Framebuffer = Object<traits::Framebuffer>;
using Renderbuffer = Object<traits::Renderbuffer>;
using VertexArray = Object<traits::VertexArray>;
using Query = Object<traits::Query>;
using Program = Object<traits::Program>;
using Shader = Object<traits::Shader>;

}  // namespace envlight::gl
