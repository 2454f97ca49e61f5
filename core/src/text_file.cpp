#include "envlight/core/text_file.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "envlight/core/error.h"

namespace envlight {

std::string readTextFile(const std::string& path) {
  std::stringstream s;
  if (path == "-") {
    s << std::cin.rdbuf();
    return s.str();
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throwInputError(path, "no such file");
  std::ifstream in(path, std::ios::binary);
  s << in.rdbuf();
  if (in.bad()) throwInputError(path, "cannot read");
  return s.str();
}

}  // namespace envlight
