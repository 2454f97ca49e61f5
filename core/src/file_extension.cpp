#include "envlight/core/file_extension.h"

#include <cctype>
#include <filesystem>

namespace envlight {

std::string lowercaseExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace envlight
