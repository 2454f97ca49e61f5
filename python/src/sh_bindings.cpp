// envlight.sh: projection, irradiance, rotation and windowing of plain coefficient arrays
// ((n, 3) float64, n = (L + 1)^2, the basis of sh/include/envlight/sh/basis.h).
#include <pybind11/pybind11.h>

#include "arrays.h"
#include "bindings.h"
#include "envlight/core/error.h"
#include "envlight/sh/accuracy.h"
#include "envlight/sh/basis.h"
#include "envlight/sh/project.h"
#include "envlight/sh/rotation.h"
#include "envlight/sh/window.h"

namespace envlight::python {

namespace {

int checkedOrder(int order) {
  if (order < 0 || order > sh::kMaxOrder) {
    throwUsageError("order",
                    std::to_string(order) + " is out of range 0.." + std::to_string(sh::kMaxOrder));
  }
  return order;
}

py::array_t<double> project(const FloatArray& image, int order) {
  const ImageRGB map = imageFromArray(image, "image");
  checkedOrder(order);
  sh::ShRgb sh;
  {
    py::gil_scoped_release release;
    sh = sh::projectLatLong(map, order);
  }
  return arrayFromSh(sh);
}

// Evaluates `f` (irradiance or radiance coefficients) at each direction.
py::array_t<double> evaluate(const sh::ShRgb& f, const std::vector<glm::dvec3>& dirs) {
  std::vector<glm::dvec3> values(dirs.size());
  {
    py::gil_scoped_release release;
    for (std::size_t k = 0; k < dirs.size(); ++k) values[k] = f.eval(dirs[k]);
  }
  return arrayFromVectors(values);
}

}  // namespace

void addShFunctions(py::module_& m) {
  m.def(
      "project", &project, py::arg("image"), py::arg("order"),
      "Radiance SH coefficients, (n, 3) float64 with n = (order + 1)^2, of an H x W x 3 lat-long\n"
      "image (row 0 at the top), with exact texel integrals (sh/include/envlight/sh/project.h).\n"
      "The pixels are used as they are: envlight.load_environment reads a file as `envlight\n"
      "bake` does (negatives clamped, NaN refused).");
  m.def(
      "brute_force_irradiance",
      [](const FloatArray& image, const DoubleArray& normals) {
        const ImageRGB map = imageFromArray(image, "image");
        const std::vector<glm::dvec3> n = directionsFromArray(normals, "normals");
        std::vector<glm::dvec3> e;
        {
          py::gil_scoped_release release;
          e = sh::bruteForceIrradiance(map, n);
        }
        return arrayFromVectors(e);
      },
      py::arg("image"), py::arg("normals"),
      "Ground truth: the irradiance (k, 3) of the piecewise-constant lat-long image itself at (k, "
      "3)\n"
      "normals, integrated directly, no SH (sh/include/envlight/sh/accuracy.h; what `envlight\n"
      "bake` measures its error against, and `envlight sh eval --exact --irradiance`).");
  m.def(
      "fibonacci_sphere",
      [](int n, bool antipodal) {
        if (n < 1 || n > 10000000)
          throwUsageError("n", std::to_string(n) + " is out of range 1..10000000");
        return arrayFromVectors(antipodal ? sh::antipodalFibonacciSphere(n)
                                          : sh::fibonacciSphere(n));
      },
      py::arg("n"), py::arg("antipodal") = false,
      "n nearly uniform unit directions (n, 3), the Fibonacci lattice. antipodal=True: in\n"
      "antipodal pairs (the upper half, then the negations of its first n // 2), the normals\n"
      "the bake measures its error at.");
  m.def("max_supported_order", &sh::maxSupportedOrder, py::arg("width"), py::arg("height"),
        "The highest order a width x height lat-long map resolves.");
  m.def(
      "irradiance",
      [](const DoubleArray& coeffs, const DoubleArray& normals) {
        const sh::ShRgb radiance = shFromArray(coeffs, "coeffs");
        return evaluate(sh::irradianceFromRadiance(radiance),
                        directionsFromArray(normals, "normals"));
      },
      py::arg("coeffs"), py::arg("normals"),
      "Irradiance E(n), (k, 3), on surfaces with the given (k, 3) normals, of radiance "
      "coefficients\n"
      "(the clamped-cosine convolution, Ramamoorthi & Hanrahan 2001). Normals are normalised.");
  m.def(
      "radiance",
      [](const DoubleArray& coeffs, const DoubleArray& dirs) {
        return evaluate(shFromArray(coeffs, "coeffs"), directionsFromArray(dirs, "dirs"));
      },
      py::arg("coeffs"), py::arg("dirs"), "The SH function's value, (k, 3), at (k, 3) directions.");
  m.def(
      "rotate",
      [](const DoubleArray& coeffs, const DoubleArray& matrix) {
        return arrayFromSh(
            sh::rotate(shFromArray(coeffs, "coeffs"), matrixFromArray(matrix, "matrix")));
      },
      py::arg("coeffs"), py::arg("matrix"),
      "Coefficients of the function rotated by the 3 x 3 rotation `matrix` (acting on column\n"
      "vectors, M @ d): g(M d) = f(d). Refuses reflections, scales and shears.");
  m.def(
      "window",
      [](const DoubleArray& coeffs, const std::string& kind, double strength) {
        const sh::ShRgb f = shFromArray(coeffs, "coeffs");
        const sh::WindowKind k = sh::parseWindowKind(kind);
        if (k == sh::WindowKind::Auto)
          return arrayFromSh(sh::applyWindow(f, sh::autoWindow(f).factors));
        return arrayFromSh(sh::applyWindow(f, sh::windowFactors(k, f.order, strength)));
      },
      py::arg("coeffs"), py::arg("kind"), py::arg("strength") = 1.0,
      "Band-wise windowed coefficients: kind 'none', 'hann', 'lanczos', 'gauss' at `strength`\n"
      "(sh/include/envlight/sh/window.h), or 'auto': the weakest Gaussian window that leaves no\n"
      "negative radiance (strength ignored).");
}

}  // namespace envlight::python
