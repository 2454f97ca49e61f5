// Reading a whole text input file ('-' is stdin), with envlight's errors.
#pragma once

#include <string>

namespace envlight {

// Throws Error(Input) naming `path` when it is missing or unreadable.
std::string readTextFile(const std::string& path);

}  // namespace envlight
