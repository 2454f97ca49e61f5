#include "arrays.h"

#include <cmath>
#include <cstring>

#include "envlight/core/error.h"
#include "envlight/sh/basis.h"

namespace envlight::python {

namespace {

std::string shapeOf(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

void requireRows3(const py::array& a, const std::string& name) {
  if (a.ndim() != 2 || a.shape(1) != 3) {
    throwUsageError(name, "expected a (k, 3) array, got shape " + shapeOf(a));
  }
}

}  // namespace

ImageRGB imageFromArray(const FloatArray& image, const std::string& name, bool requireFinite) {
  if (image.ndim() != 3 || image.shape(2) != 3 || image.shape(0) < 1 || image.shape(1) < 1) {
    throwUsageError(name, "expected an H x W x 3 image (float32), got shape " + shapeOf(image));
  }
  const py::ssize_t h = image.shape(0), w = image.shape(1);
  if (h > 16384 || w > 16384)
    throwUsageError(name, "width and height must be 1 to 16384, got " + shapeOf(image));
  ImageRGB out(static_cast<int>(w), static_cast<int>(h));
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float));
  std::memcpy(out.pixels.data(), image.data(), out.pixels.size() * sizeof(glm::vec3));
  for (std::size_t k = 0; requireFinite && k < out.pixels.size(); ++k) {
    const glm::vec3& p = out.pixels[k];
    if (!std::isfinite(p.r) || !std::isfinite(p.g) || !std::isfinite(p.b)) {
      throwUsageError(name, "pixel (row " + std::to_string(k / std::size_t(w)) + ", column " +
                                std::to_string(k % std::size_t(w)) + ") is not finite");
    }
  }
  return out;
}

sh::ShRgb shFromArray(const DoubleArray& coeffs, const std::string& name) {
  requireRows3(coeffs, name);
  const py::ssize_t n = coeffs.shape(0);
  const int order = int(std::lround(std::sqrt(double(n)))) - 1;
  if (order < 0 || order > sh::kMaxOrder || sh::coefficientCount(order) != n) {
    throwUsageError(name, std::to_string(n) +
                              " coefficients is not (L + 1)^2 for an order L in 0.." +
                              std::to_string(sh::kMaxOrder));
  }
  sh::ShRgb out(order);
  const double* p = coeffs.data();
  for (py::ssize_t k = 0; k < n; ++k) {
    out.coeffs[std::size_t(k)] = glm::dvec3(p[3 * k], p[3 * k + 1], p[3 * k + 2]);
    if (!std::isfinite(p[3 * k]) || !std::isfinite(p[3 * k + 1]) || !std::isfinite(p[3 * k + 2])) {
      throwUsageError(name, "coefficient " + std::to_string(k) + " is not finite");
    }
  }
  return out;
}

py::array_t<double> arrayFromSh(const sh::ShRgb& sh) {
  return arrayFromVectors(sh.coeffs);
}

std::vector<glm::dvec3> directionsFromArray(const DoubleArray& dirs, const std::string& name) {
  requireRows3(dirs, name);
  std::vector<glm::dvec3> out(std::size_t(dirs.shape(0)));
  const double* p = dirs.data();
  for (std::size_t k = 0; k < out.size(); ++k) {
    const glm::dvec3 d(p[3 * k], p[3 * k + 1], p[3 * k + 2]);
    const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    if (!std::isfinite(len) || len < 1e-12) {
      throwUsageError(name, "row " + std::to_string(k) + ": not a finite, non-zero direction");
    }
    out[k] = d / len;
  }
  return out;
}

glm::dmat3 matrixFromArray(const DoubleArray& m, const std::string& name) {
  if (m.ndim() != 2 || m.shape(0) != 3 || m.shape(1) != 3) {
    throwUsageError(name, "expected a 3 x 3 matrix, got shape " + shapeOf(m));
  }
  glm::dmat3 r;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) r[col][row] = m.at(row, col);
  return r;
}

py::array_t<double> arrayFromVectors(const std::vector<glm::dvec3>& values) {
  py::array_t<double> out({py::ssize_t(values.size()), py::ssize_t(3)});
  double* p = out.mutable_data();
  for (std::size_t k = 0; k < values.size(); ++k) {
    p[3 * k] = values[k].x;
    p[3 * k + 1] = values[k].y;
    p[3 * k + 2] = values[k].z;
  }
  return out;
}

py::array_t<float> arrayTakingOver(std::vector<glm::vec3>&& values) {
  auto* owned = new std::vector<glm::vec3>(std::move(values));
  py::capsule release(owned, [](void* p) { delete static_cast<std::vector<glm::vec3>*>(p); });
  return py::array_t<float>({py::ssize_t(owned->size()), py::ssize_t(3)},
                            reinterpret_cast<const float*>(owned->data()), release);
}

py::array_t<float> arrayTakingOver(ImageRGB&& image) {
  const py::ssize_t h = image.height, w = image.width;
  return arrayTakingOver(std::move(image.pixels))
      .attr("reshape")(h, w, 3)
      .cast<py::array_t<float>>();
}

}  // namespace envlight::python
