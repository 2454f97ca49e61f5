// Bad inputs that are easier to make than to commit: binary EXRs broken in a precise
// way, and files too large or too repetitive to keep in the corpus.
#pragma once

#include <filesystem>

namespace envlight::test {

// Writes into `dir`: truncated.exr, huge_header.exr (a valid EXR whose dataWindow is
// patched to 200000 x 100000), nan.exr, inf.exr, tiny.exr (4 x 2, supports order 1),
// too_many_lights.json (4097 lights) and probe_inside.json.
void writeGeneratedInputs(const std::filesystem::path& dir);

// A bumpy grid mesh of 160 000 vertices (OBJ), for interrupting long runs.
void writeBigGrid(const std::filesystem::path& path);

}  // namespace envlight::test
