// A file name's extension in lower case, for the choices made by it (a reader's guards,
// an output's format, what a dropped file is).
#pragma once

#include <string>

namespace envlight {

// ".exr" for "Map.EXR" (std::filesystem's extension: the last dot of the file name, not a
// leading one), "" for none.
std::string lowercaseExtension(const std::string& path);

}  // namespace envlight
