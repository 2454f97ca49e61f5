// The OpenImageIO module (core/oiio/envlight_oiio_abi.h), dlopen()ed on first need and kept
// loaded for the life of the process (never dlclose()d: OIIO's plugins and caches outlive
// any one call, and unloading them at exit would race their static destructors).
// Internal to core.
#pragma once

#include <string>

#include "envlight_oiio_abi.h"

namespace envlight::detail {

struct OiioModule {
#define ENVLIGHT_OIIO_MEMBER(type, name) type name = nullptr;
  ENVLIGHT_OIIO_SYMBOLS(ENVLIGHT_OIIO_MEMBER)
#undef ENVLIGHT_OIIO_MEMBER
  std::string path;  // the file it was loaded from
};

// The module. Throws Error(Runtime) about `file` (the image that needs it) when it cannot
// be found or loaded, naming every place looked in and $ENVLIGHT_OIIO_MODULE.
const OiioModule& oiioModule(const std::string& file);

}  // namespace envlight::detail
