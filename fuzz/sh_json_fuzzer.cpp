// sh.json reading: valid files give a model that evaluates to finite values; invalid
// ones throw envlight::Error(Input). Anything else is a bug.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "envlight/core/error.h"
#include "envlight/sh/sh_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const envlight::sh::ShFile file = envlight::sh::readShJson(text, "fuzz.json");
    const glm::dvec3 up(0.0, 1.0, 0.0);
    const glm::dvec3 radiance = file.model.radiance(up);
    if (!std::isfinite(radiance.r) || !std::isfinite(radiance.g) || !std::isfinite(radiance.b))
      std::abort();
  } catch (const envlight::Error& e) {
    if (e.kind() != envlight::ErrorKind::Input) std::abort();
  }
  return 0;
}
