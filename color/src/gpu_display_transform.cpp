// The GPU display path: OCIO's GLSL 4.0 for the same processor as the CPU path, in a
// full-screen pass. OCIO gives the shader text, its LUTs (1D as 1D/2D textures, 3D as 3D
// textures) and its uniforms; this file is the small GL builder Debian's OCIO lacks.
#include "envlight/color/gpu_display_transform.h"

#include <algorithm>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "display_processor.h"
#include "envlight/core/error.h"
#include "envlight/gl/objects.h"
#include "envlight/gl/program.h"
#include "envlight_color_embedded.h"

namespace envlight::color {

namespace {

struct Lut {
  gl::Texture texture;
  GLenum target;
  std::string sampler;
};

struct Uniform {
  GLint location;
  OCIO::GpuShaderDesc::UniformData data;
};

GLint filterFor(OCIO::Interpolation interpolation) {
  return interpolation == OCIO::INTERP_NEAREST ? GL_NEAREST : GL_LINEAR;
}

Lut make3dLut(const OCIO::GpuShaderDescRcPtr& desc, unsigned index) {
  const char* textureName = nullptr;
  const char* samplerName = nullptr;
  unsigned edge = 0;
  OCIO::Interpolation interpolation = OCIO::INTERP_LINEAR;
  desc->get3DTexture(index, textureName, samplerName, edge, interpolation);
  const float* values = nullptr;
  desc->get3DTextureValues(index, values);
  Lut lut{gl::Texture(GL_TEXTURE_3D), GL_TEXTURE_3D, samplerName};
  glTextureStorage3D(lut.texture, 1, GL_RGB32F, GLsizei(edge), GLsizei(edge), GLsizei(edge));
  glTextureSubImage3D(lut.texture, 0, 0, 0, 0, GLsizei(edge), GLsizei(edge), GLsizei(edge), GL_RGB,
                      GL_FLOAT, values);
  const GLint filter = filterFor(interpolation);
  glTextureParameteri(lut.texture, GL_TEXTURE_MIN_FILTER, filter);
  glTextureParameteri(lut.texture, GL_TEXTURE_MAG_FILTER, filter);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) {
    glTextureParameteri(lut.texture, wrap, GL_CLAMP_TO_EDGE);
  }
  return lut;
}

Lut make1dLut(const OCIO::GpuShaderDescRcPtr& desc, unsigned index) {
  const char* textureName = nullptr;
  const char* samplerName = nullptr;
  unsigned width = 0, height = 0;
  OCIO::GpuShaderDesc::TextureType channel = OCIO::GpuShaderDesc::TEXTURE_RGB_CHANNEL;
  OCIO::Interpolation interpolation = OCIO::INTERP_LINEAR;
  desc->getTexture(index, textureName, samplerName, width, height, channel, interpolation);
  const float* values = nullptr;
  desc->getTextureValues(index, values);
  const bool red = channel == OCIO::GpuShaderDesc::TEXTURE_RED_CHANNEL;
  const GLenum internal = red ? GL_R32F : GL_RGB32F;
  const GLenum format = red ? GL_RED : GL_RGB;
  // OCIO declares a sampler1D for a one-row LUT and a sampler2D for a folded long one.
  const GLenum target = height > 1 ? GL_TEXTURE_2D : GL_TEXTURE_1D;
  Lut lut{gl::Texture(target), target, samplerName};
  if (target == GL_TEXTURE_2D) {
    glTextureStorage2D(lut.texture, 1, internal, GLsizei(width), GLsizei(height));
    glTextureSubImage2D(lut.texture, 0, 0, 0, GLsizei(width), GLsizei(height), format, GL_FLOAT,
                        values);
  } else {
    glTextureStorage1D(lut.texture, 1, internal, GLsizei(width));
    glTextureSubImage1D(lut.texture, 0, 0, GLsizei(width), format, GL_FLOAT, values);
  }
  const GLint filter = filterFor(interpolation);
  glTextureParameteri(lut.texture, GL_TEXTURE_MIN_FILTER, filter);
  glTextureParameteri(lut.texture, GL_TEXTURE_MAG_FILTER, filter);
  glTextureParameteri(lut.texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(lut.texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return lut;
}

void setUniform(const Uniform& u) {
  using OCIO::GpuShaderDesc;
  switch (u.data.m_type) {
    case OCIO::UNIFORM_DOUBLE:
      glUniform1f(u.location, float(u.data.m_getDouble()));
      break;
    case OCIO::UNIFORM_BOOL:
      glUniform1i(u.location, u.data.m_getBool() ? 1 : 0);
      break;
    case OCIO::UNIFORM_FLOAT3: {
      const OCIO::Float3& v = u.data.m_getFloat3();
      glUniform3f(u.location, v[0], v[1], v[2]);
      break;
    }
    case OCIO::UNIFORM_VECTOR_FLOAT:
      glUniform1fv(u.location, GLsizei(u.data.m_vectorFloat.m_getSize()),
                   u.data.m_vectorFloat.m_getVector());
      break;
    case OCIO::UNIFORM_VECTOR_INT:
      glUniform1iv(u.location, GLsizei(u.data.m_vectorInt.m_getSize()),
                   u.data.m_vectorInt.m_getVector());
      break;
    default:
      break;
  }
}

constexpr const char* kFragmentMain = R"(
in vec2 uv;
uniform sampler2D sceneLinear;
layout(location = 0) out vec4 outColor;

void main() {
  vec4 linear = vec4(texture(sceneLinear, uv).rgb, 1.0);
  outColor = vec4(clamp(envlightDisplay(linear).rgb, 0.0, 1.0), 1.0);
}
)";

}  // namespace

struct GpuDisplayTransform::State {
  ViewSettings settings;
  gl::Program program;
  gl::VertexArray vao;
  GLuint sampler = 0;
  GLint sceneLinearLocation = -1;
  std::vector<Lut> luts;
  std::vector<Uniform> uniforms;
  // The uniforms' getters read the dynamic properties of this GPU processor's ops: it
  // lives as long as they do.
  OCIO::ConstGPUProcessorRcPtr gpuProcessor;
  OCIO::GpuShaderDescRcPtr desc;
  OCIO::DynamicPropertyDoubleRcPtr exposure, gamma;
  ~State() {
    if (sampler != 0) glDeleteSamplers(1, &sampler);
  }
};

GpuDisplayTransform::GpuDisplayTransform(const ColorConfig& config, const ViewSettings& settings)
    : state_(std::make_unique<State>()) {
  state_->settings = config.resolve(settings);
  const OCIO::ConstProcessorRcPtr processor = makeDisplayProcessor(config, state_->settings, true);
  OCIO::GpuShaderDescRcPtr desc = OCIO::GpuShaderDesc::CreateShaderDesc();
  desc->setLanguage(OCIO::GPU_LANGUAGE_GLSL_4_0);
  desc->setFunctionName("envlightDisplay");
  desc->setResourcePrefix("ocio_");
  try {
    state_->gpuProcessor = processor->getDefaultGPUProcessor();
    state_->gpuProcessor->extractGpuShaderInfo(desc);
  } catch (const OCIO::Exception& e) {
    throw Error(ErrorKind::Runtime, config.source(),
                std::string("OCIO cannot make a GPU shader: ") + e.what());
  }
  const std::string fragment =
      std::string("#version 450 core\n") + desc->getShaderText() + kFragmentMain;
  state_->program = gl::linkProgram(
      {{GL_VERTEX_SHADER, embedded::display_vert, "color/display.vert.glsl"},
       {GL_FRAGMENT_SHADER, fragment, "OCIO display (" + state_->settings.view + ")"}});
  for (unsigned i = 0; i < desc->getNum3DTextures(); ++i)
    state_->luts.push_back(make3dLut(desc, i));
  for (unsigned i = 0; i < desc->getNumTextures(); ++i) state_->luts.push_back(make1dLut(desc, i));
  for (unsigned i = 0; i < desc->getNumUniforms(); ++i) {
    OCIO::GpuShaderDesc::UniformData data;
    const char* name = desc->getUniform(i, data);
    state_->uniforms.push_back({glGetUniformLocation(state_->program, name), data});
  }
  state_->sceneLinearLocation = glGetUniformLocation(state_->program, "sceneLinear");
  OCIO::DynamicPropertyRcPtr exposure = desc->getDynamicProperty(OCIO::DYNAMIC_PROPERTY_EXPOSURE);
  OCIO::DynamicPropertyRcPtr gamma = desc->getDynamicProperty(OCIO::DYNAMIC_PROPERTY_GAMMA);
  state_->exposure = OCIO::DynamicPropertyValue::AsDouble(exposure);
  state_->gamma = OCIO::DynamicPropertyValue::AsDouble(gamma);
  state_->desc = desc;
  // The shader's properties start at the transform's neutral values, not the ones set on
  // it (OCIO 2.1): set them as a change would.
  setExposure(state_->settings.exposureEv);
  setGamma(state_->settings.gamma);
  glCreateSamplers(1, &state_->sampler);
  glSamplerParameteri(state_->sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glSamplerParameteri(state_->sampler, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glSamplerParameteri(state_->sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(state_->sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

GpuDisplayTransform::~GpuDisplayTransform() = default;
GpuDisplayTransform::GpuDisplayTransform(GpuDisplayTransform&&) noexcept = default;
GpuDisplayTransform& GpuDisplayTransform::operator=(GpuDisplayTransform&&) noexcept = default;

const ViewSettings& GpuDisplayTransform::settings() const {
  return state_->settings;
}

void GpuDisplayTransform::setExposure(float exposureEv) {
  state_->exposure->setValue(double(exposureEv));
  state_->settings.exposureEv = exposureEv;
}

void GpuDisplayTransform::setGamma(float gamma) {
  state_->gamma->setValue(exposureContrastGamma(gamma));
  state_->settings.gamma = gamma;
}

void GpuDisplayTransform::draw(GLuint sceneLinearTexture) const {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glUseProgram(state_->program);
  // Unit 0 is the image; OCIO's LUTs follow on units 1..n.
  glBindTextureUnit(0, sceneLinearTexture);
  glBindSampler(0, state_->sampler);
  glUniform1i(state_->sceneLinearLocation, 0);
  for (std::size_t i = 0; i < state_->luts.size(); ++i) {
    const GLuint unit = GLuint(i + 1);
    glBindTextureUnit(unit, state_->luts[i].texture);
    glUniform1i(glGetUniformLocation(state_->program, state_->luts[i].sampler.c_str()),
                GLint(unit));
  }
  for (const Uniform& u : state_->uniforms) setUniform(u);
  glBindVertexArray(state_->vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glBindSampler(0, 0);
  glUseProgram(0);
}

ImageRGB GpuDisplayTransform::apply(const ImageRGB& sceneLinear) const {
  const int w = sceneLinear.width, h = sceneLinear.height;
  if (w <= 0 || h <= 0) return ImageRGB(w, h);
  // GL rows are bottom-up: upload flipped so the read-back comes out top-down.
  std::vector<glm::vec3> flipped(sceneLinear.pixels.size());
  for (int y = 0; y < h; ++y) {
    std::copy_n(&sceneLinear.pixels[std::size_t(h - 1 - y) * w], w, &flipped[std::size_t(y) * w]);
  }
  gl::Texture source(GL_TEXTURE_2D), target(GL_TEXTURE_2D);
  glTextureStorage2D(source, 1, GL_RGBA32F, w, h);
  glTextureSubImage2D(source, 0, 0, 0, w, h, GL_RGB, GL_FLOAT, flipped.data());
  glTextureStorage2D(target, 1, GL_RGBA32F, w, h);
  gl::Framebuffer framebuffer;
  glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0, target, 0);
  if (glCheckNamedFramebufferStatus(framebuffer, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw Error(ErrorKind::Runtime, "OpenGL",
                "the display transform's RGBA32F target is not renderable");
  }
  GLint previousFramebuffer = 0;
  GLint previousViewport[4] = {};
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousFramebuffer);
  glGetIntegerv(GL_VIEWPORT, previousViewport);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, w, h);
  draw(source);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previousFramebuffer));
  glViewport(previousViewport[0], previousViewport[1], previousViewport[2], previousViewport[3]);

  std::vector<glm::vec4> rgba(std::size_t(w) * h);
  glGetTextureImage(target, 0, GL_RGBA, GL_FLOAT, GLsizei(rgba.size() * sizeof(glm::vec4)),
                    rgba.data());
  ImageRGB out(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) out.at(x, y) = glm::vec3(rgba[std::size_t(h - 1 - y) * w + x]);
  }
  return out;
}

}  // namespace envlight::color
