// A guard in front of libpng (through OpenImageIO), like checkExrHeader for OpenEXR:
// libpng 1.6 allocates and clears whatever length a chunk declares before reading it, so
// a 274-byte file declaring a 2 GB text chunk takes seconds and gigabytes (found by
// fuzz_environment). Internal to core.
#pragma once

#include <cstdint>
#include <string>

namespace envlight::detail {

// When `path` starts with PNG's signature: refuses a chunk whose declared length exceeds
// what the file holds after it. Throws Error(Input) naming `path` and the chunk; files
// that are not PNG, and everything else odd, are left to the reader.
void checkPngChunks(const std::string& path, std::uintmax_t fileSize);

}  // namespace envlight::detail
