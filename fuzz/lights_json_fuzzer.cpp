// lights.json parsing: any text either parses into valid lights or throws
// envlight::Error(Input). Anything else (a crash, another exception, a light with
// non-finite or out-of-range fields) is a bug.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "envlight/core/error.h"
#include "envlight/sh/lights.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    glm::dvec3 probe;
    const auto lights = envlight::sh::parseLightsJson(text, "fuzz.json", probe);
    for (const envlight::sh::Light& l : lights) {
      const double fields[] = {l.intensity, l.radius,     l.angularRadius, l.coneAngle,
                               l.color.r,   l.position.x, l.direction.y,   probe.z};
      for (double f : fields) {
        if (!std::isfinite(f)) std::abort();  // the parser promised finite values
      }
    }
  } catch (const envlight::Error& e) {
    if (e.kind() != envlight::ErrorKind::Input) std::abort();
  }
  return 0;
}
