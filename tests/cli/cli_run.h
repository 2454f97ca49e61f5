// Running the built `envlight` as a user does, capturing its exit code and output.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace envlight::test {

struct CliRun {
  int exitCode = -1;
  std::string output;  // stdout and stderr together
};

// `stdoutOnly` drops stderr (notes, progress) for commands whose stdout is parsed;
// `environment` ("NAME=value ...") is set for this run only.
inline CliRun runCli(const std::string& args, bool stdoutOnly = false,
                     const std::string& environment = {}) {
  CliRun r;
  const std::string command = (environment.empty() ? "" : "env " + environment + " ") +
                              std::string(ENVLIGHT_CLI) + " " + args +
                              (stdoutOnly ? " 2>/dev/null" : " 2>&1");
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe))
    r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace envlight::test
