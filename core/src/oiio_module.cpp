#include "oiio_module.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "envlight/core/error.h"

namespace envlight::detail {

namespace {

// Where the module may be, in order (core/CMakeLists.txt defines the macros):
//   $ENVLIGHT_OIIO_MODULE, when set: that file only;
//   beside the executable or library holding this code, and at the installed layout's
//   place relative to it (bin/ -> lib/envlight/), so a relocated install finds its own;
//   the configured install location, then the build tree (the other way round for an
//   executable inside the build tree: tests, fuzzers, the CLI run from the build folder).
std::vector<std::string> candidates() {
  const char* override = std::getenv("ENVLIGHT_OIIO_MODULE");
  if (override && *override) return {override};
  // The running executable (/proc/self/exe: absolute, whatever the working folder), and
  // the shared object holding this code when it is not the executable (the Python module).
  std::vector<std::filesystem::path> homes;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) homes.push_back(exe.parent_path());
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&oiioModule), &info) && info.dli_fname && *info.dli_fname) {
    const std::filesystem::path dir =
        std::filesystem::absolute(info.dli_fname, ec).parent_path().lexically_normal();
    if (!ec && (homes.empty() || dir != homes.front())) homes.push_back(dir);
  }
  std::vector<std::string> paths;
  for (const std::filesystem::path& dir : homes) {
    paths.push_back((dir / ENVLIGHT_OIIO_MODULE_NAME).string());
    paths.push_back((dir / ENVLIGHT_OIIO_MODULE_FROM_BINDIR / ENVLIGHT_OIIO_MODULE_NAME)
                        .lexically_normal()
                        .string());
  }
  // Code running from the build tree (a test, a fuzzer, build/cli/envlight, the Python
  // module there) takes the module built with it before any installed one.
  const std::string buildDir = ENVLIGHT_BUILD_DIR "/";
  bool inBuildTree = false;
  for (const std::filesystem::path& dir : homes)
    inBuildTree |= (dir.string() + "/").compare(0, buildDir.size(), buildDir) == 0;
  paths.push_back(inBuildTree ? ENVLIGHT_OIIO_MODULE_BUILT : ENVLIGHT_OIIO_MODULE_INSTALLED);
  paths.push_back(inBuildTree ? ENVLIGHT_OIIO_MODULE_INSTALLED : ENVLIGHT_OIIO_MODULE_BUILT);
  return paths;
}

struct Loaded {
  OiioModule module;
  std::string failure;  // empty when loaded
};

Loaded load() {
  Loaded result;
  std::string tried;
  for (const std::string& path : candidates()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      tried += "\n  " + path + " (absent)";
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      tried += "\n  " + path + " (" + (why ? why : "dlopen failed") + ")";
      continue;
    }
    OiioModule& m = result.module;
    std::string missing;
#define ENVLIGHT_OIIO_LOOKUP(type, name)                 \
  m.name = reinterpret_cast<type>(dlsym(handle, #name)); \
  if (!m.name) missing += std::string(missing.empty() ? "" : ", ") + #name;
    ENVLIGHT_OIIO_SYMBOLS(ENVLIGHT_OIIO_LOOKUP)
#undef ENVLIGHT_OIIO_LOOKUP
    if (missing.empty() && m.envlight_oiio_abi_version() != ENVLIGHT_OIIO_ABI_VERSION) {
      missing = "interface version " + std::to_string(m.envlight_oiio_abi_version()) +
                " instead of " + std::to_string(ENVLIGHT_OIIO_ABI_VERSION);
    }
    if (!missing.empty()) {
      tried += "\n  " + path + " (not this envlight's module: " + missing + ")";
      dlclose(handle);
      m = OiioModule{};
      continue;
    }
    m.path = path;
    return result;  // the handle stays open for the life of the process
  }
  result.failure =
      "reading or writing this format needs envlight's OpenImageIO module (" +
      std::string(ENVLIGHT_OIIO_MODULE_NAME) +
      "), which cannot be loaded; set ENVLIGHT_OIIO_MODULE to its path. Looked for:" + tried;
  return result;
}

}  // namespace

const OiioModule& oiioModule(const std::string& file) {
  static const Loaded loaded = load();  // thread-safe, once
  if (!loaded.failure.empty()) throwRuntimeError(file, loaded.failure);
  return loaded.module;
}

}  // namespace envlight::detail
