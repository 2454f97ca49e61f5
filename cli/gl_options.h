// The CLI's OpenGL context options: GL debug messages (debug builds) go to stderr.
#pragma once

#include <iostream>

#include "envlight/gl/context.h"

namespace envlight::cli {

inline gl::ContextOptions glOptions() {
  gl::ContextOptions options;
  options.debugSink = [](const std::string& message) {
    std::cerr << "envlight: " << message << "\n";
  };
  return options;
}

}  // namespace envlight::cli
