// Runs the built `envlight` (ENVLIGHT_CLI) through the shell and captures what a user
// sees: the exit code and stdout + stderr together.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace envlight::test {

struct CliRun {
  int exitCode = -1;  // -1: killed by a signal (a crash is never a clean error)
  std::string output;
};

// `environment`: assignments put before the command, e.g. "ENVLIGHT_GL_DISABLE=1".
inline CliRun runCli(const std::string& args, const std::string& environment = "") {
  CliRun r;
  const std::string command =
      (environment.empty() ? "" : "env " + environment + " ") + std::string(ENVLIGHT_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace envlight::test
