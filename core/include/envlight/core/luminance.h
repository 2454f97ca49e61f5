// Rec.709 luminance of scene-linear RGB (the working space of docs/conventions.md).
#pragma once

#include <glm/vec3.hpp>

namespace envlight {

template <typename T>
constexpr T luminance(const glm::vec<3, T>& c) {
  return T(0.2126) * c.r + T(0.7152) * c.g + T(0.0722) * c.b;
}

}  // namespace envlight
