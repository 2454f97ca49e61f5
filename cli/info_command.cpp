// `envlight info`: the OpenGL context and library versions this build runs with.
#include <OpenColorIO/OpenColorIO.h>
#include <assimp/version.h>
#include <embree3/rtcore.h>
#include <tbb/info.h>

#include <iostream>

#include "commands.h"
#include "envlight/color/color_config.h"
#include "envlight/core/atomic_file.h"
#include "envlight/core/error.h"
#include "envlight/core/image_io.h"
#include "envlight/core/version.h"
#include "envlight/gl/context.h"
#include "gl_options.h"

namespace envlight::cli {

void addInfoCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "info", "Print the OpenGL context, library versions, threads and OCIO config");
  auto writeConfig = std::make_shared<std::string>();
  cmd->add_option(
      "--write-ocio-config", *writeConfig,
      "Write the OCIO config in use (envlight's own, or $OCIO's) to this file, for other tools");
  cmd->callback([&action, writeConfig] {
    action = [writeConfig] {
      const color::ColorConfig colorConfig = color::ColorConfig::fromEnvironment();
      if (!writeConfig->empty()) {
        writeTextFileAtomically(*writeConfig, colorConfig.serialize());
        std::cout << "wrote " << *writeConfig << " (OCIO config: " << colorConfig.source() << ")\n";
        return 0;
      }
      std::cout << "envlight " << versionString() << "\n";
      // Non-EXR images go through the OpenImageIO module: loading it here also shows
      // whether this installation has it.
      try {
        const OpenImageIoModule oiio = openImageIoModule();
        std::cout << "OpenImageIO " << oiio.version << " (" << oiio.path << ")\n";
      } catch (const Error& e) {
        std::cout << "OpenImageIO not available (" << e.what() << ")\n";
      }
      std::cout << "OpenColorIO " << OCIO_NAMESPACE::GetVersion() << "\n"
                << "Embree " << RTC_VERSION_STRING << "\n"
                << "assimp " << aiGetVersionMajor() << "." << aiGetVersionMinor() << "."
                << aiGetVersionPatch() << "\n"
                << "threads " << tbb::info::default_concurrency() << "\n";
      std::cout << "OCIO config " << colorConfig.source() << " ($OCIO replaces it)\n";
      for (const std::string& display : colorConfig.displays()) {
        std::cout << "  display '" << display << "': views";
        for (const std::string& view : colorConfig.views(display)) std::cout << " '" << view << "'";
        std::cout << "\n";
      }
      std::cout.flush();
      // The context last: when it cannot be made, the versions above are still useful.
      auto context = gl::createHeadlessContext(glOptions());
      const gl::ContextInfo& info = context->info();
      std::cout << "OpenGL " << info.major << "." << info.minor << " core (" << info.backend
                << ")\n"
                << "  vendor   " << info.vendor << "\n"
                << "  renderer " << info.renderer << "\n"
                << "  version  " << info.version << "\n"
                << "  GLSL     " << info.glslVersion << "\n";
      return 0;
    };
  });
}

}  // namespace envlight::cli
