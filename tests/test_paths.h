// Paths the tests use: bundled data in the source tree, and a fresh scratch folder.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include <functional>

#include "envlight/core/error.h"

namespace envlight::test {

inline std::string sourcePath(const std::string& relative) {
  return std::string(ENVLIGHT_SOURCE_DIR) + "/" + relative;
}

// A model of Debian's assimp-testmodels (scripts/install-deps installs it), by its path
// under /usr/share/assimp/models, e.g. "OBJ/spider.obj".
inline std::string assimpModel(const std::string& relative) {
  return "/usr/share/assimp/models/" + relative;
}

// A scratch folder unique to the running test, emptied on creation.
inline std::filesystem::path scratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() / "envlight-tests" /
             (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Names of the files in `dir` (to check nothing half-written or temporary is left).
inline std::vector<std::string> filesIn(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The kind of envlight::Error that `f` throws (a test failure when it throws none).
inline ErrorKind errorKindOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.kind();
  }
  ADD_FAILURE() << "no envlight::Error thrown";
  return ErrorKind::Runtime;
}

}  // namespace envlight::test
