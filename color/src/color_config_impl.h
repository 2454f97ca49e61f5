// What ColorConfig holds: the OCIO config and where it came from. Private to color/.
#pragma once

#include <OpenColorIO/OpenColorIO.h>

#include <string>

#include "envlight/color/color_config.h"

namespace envlight::color {

namespace OCIO = OCIO_NAMESPACE;

struct ColorConfig::Impl {
  OCIO::ConstConfigRcPtr config;
  std::string source;
};

}  // namespace envlight::color
