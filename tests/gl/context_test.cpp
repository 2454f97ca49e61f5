// Runs on Mesa llvmpipe in CI: never skipped.
#include "envlight/gl/context.h"

#include <gtest/gtest.h>

#include "envlight/core/error.h"
#include "envlight/gl/program.h"
#include "gl_tests_embedded.h"

namespace envlight::gl {
namespace {

TEST(HeadlessContext, IsOpenGL45Core) {
  auto context = createHeadlessContext();
  const ContextInfo& info = context->info();
  EXPECT_GE(info.major * 10 + info.minor, 45) << info.version;
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_NE(info.backend.find("EGL"), std::string::npos);
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
}

TEST(HeadlessContext, ComputeShaderGivesTheKnownResult) {
  auto context = createHeadlessContext();
  Program program =
      linkProgram({{GL_COMPUTE_SHADER, test::shaders::squares_comp, "squares.comp.glsl"}});
  const GLuint count = 1000;
  Buffer buffer;
  glNamedBufferStorage(buffer, count * sizeof(GLuint), nullptr, GL_DYNAMIC_STORAGE_BIT);
  glUseProgram(program);
  glUniform1ui(glGetUniformLocation(program, "offset"), 7u);
  glUniform1ui(glGetUniformLocation(program, "count"), count);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffer);
  glDispatchCompute((count + 63) / 64, 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  const std::vector<GLuint> values = readBuffer<GLuint>(buffer, count);
  for (GLuint i = 0; i < count; ++i) ASSERT_EQ(values[i], i * i + 7u) << i;
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(HeadlessContext, BrokenShaderIsARuntimeErrorWithTheLog) {
  auto context = createHeadlessContext();
  try {
    linkProgram({{GL_COMPUTE_SHADER, "#version 450 core\nvoid main() { undefined_call(); }\n",
                  "broken.comp"}});
    FAIL() << "compiled";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Runtime);
    EXPECT_EQ(e.subject(), "broken.comp");
    EXPECT_NE(std::string(e.what()).find("undefined_call"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("driver"), std::string::npos);
  }
}

TEST(HeadlessContext, TooNewAVersionIsAClearError) {
  ContextOptions options;
  options.major = 9;
  options.minor = 9;
  try {
    createHeadlessContext(options);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Runtime);
    EXPECT_NE(std::string(e.what()).find("9.9"), std::string::npos) << e.what();
  }
}

TEST(HeadlessContext, DebugOutputReachesTheSink) {
  std::vector<std::string> messages;
  ContextOptions options;
  options.debug = true;
  options.debugSink = [&](const std::string& m) { messages.push_back(m); };
  auto context = createHeadlessContext(options);
  glBindBuffer(GL_ARRAY_BUFFER, 123456);  // not a buffer name: GL_INVALID_OPERATION
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  ASSERT_FALSE(messages.empty());
  EXPECT_NE(messages[0].find("GL error"), std::string::npos) << messages[0];
}

}  // namespace
}  // namespace envlight::gl
