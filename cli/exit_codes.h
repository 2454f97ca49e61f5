// envlight's exit codes (docs/cli.md, "Errors and exit codes").
#pragma once

#include "envlight/core/error.h"

namespace envlight::cli {

enum ExitCode : int {
  kSuccess = 0,
  kUsage = 1,    // bad command line: unknown subcommand or option, value out of range
  kInput = 2,    // an input file is missing, unreadable or invalid
  kRuntime = 3,  // OpenGL, memory or output failure
};

inline int exitCodeFor(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Usage:
      return kUsage;
    case ErrorKind::Input:
      return kInput;
    case ErrorKind::Runtime:
      return kRuntime;
  }
  return kRuntime;
}

}  // namespace envlight::cli
