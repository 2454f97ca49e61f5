// numpy arrays in and out of envlight's types. Inputs are checked and read once into the
// library's own containers (ImageRGB, ShRgb, Mesh own std::vectors: that copy is the
// only one); outputs are numpy arrays that take over the library's vectors (no copy) or
// are written in place. Bad shapes and values are envlight::Error(Usage) naming the
// argument, raised in Python as envlight.UsageError (errors.h).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "envlight/core/image.h"
#include "envlight/sh/coefficients.h"

namespace envlight::python {

namespace py = pybind11;

// C-contiguous float32 / float64 views; other dtypes and strides are converted (a copy
// numpy makes only when the caller's array is not already so).
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// An H x W x 3 image (row 0 at the top, docs/conventions.md); with `requireFinite`, a NaN or
// infinite value is an Error(Usage) naming the pixel.
ImageRGB imageFromArray(const FloatArray& image, const std::string& name,
                        bool requireFinite = true);

// The image as an H x W x 3 float32 array, taking its pixels over.
py::array_t<float> arrayTakingOver(ImageRGB&& image);

// (n, 3) RGB coefficients, n = (L + 1)^2 for an order L up to sh::kMaxOrder.
sh::ShRgb shFromArray(const DoubleArray& coeffs, const std::string& name);
py::array_t<double> arrayFromSh(const sh::ShRgb& sh);

// (k, 3) finite, non-zero directions, returned normalised (the CLI's `--dirs` rule).
std::vector<glm::dvec3> directionsFromArray(const DoubleArray& dirs, const std::string& name);

// A 3 x 3 matrix M acting on column vectors (M @ d), as glm's column-major dmat3.
glm::dmat3 matrixFromArray(const DoubleArray& m, const std::string& name);

// (k, 3) float64 of `values`.
py::array_t<double> arrayFromVectors(const std::vector<glm::dvec3>& values);

// The vector's storage handed to numpy with the given shape (rows x cols, or rows when
// cols = 0): no copy; the array keeps it alive.
template <typename T>
py::array_t<T> arrayTakingOver(std::vector<T>&& values, py::ssize_t rows, py::ssize_t cols = 0) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule release(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  if (cols == 0) return py::array_t<T>({rows}, owned->data(), release);
  return py::array_t<T>({rows, cols}, owned->data(), release);
}

// (k, 3) float32 of glm::vec3s, taking the vector over.
py::array_t<float> arrayTakingOver(std::vector<glm::vec3>&& values);

}  // namespace envlight::python
