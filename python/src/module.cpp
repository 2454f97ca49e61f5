// The extension module envlight._envlight (python/envlight/__init__.py re-exports it as
// the package envlight, and its submodule sh as envlight.sh). docs/python.md.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "envlight/core/version.h"
#include "errors.h"

PYBIND11_MODULE(_envlight, m) {
  using namespace envlight::python;
  m.doc() = "envlight: SH baking of environment maps and anisotropic occlusion (docs/python.md)";
  m.attr("__version__") = envlight::versionString();
  registerErrors(m);
  pybind11::module_ sh =
      m.def_submodule("sh", "Spherical harmonics: projection, irradiance, sh.json");
  addShFunctions(sh);
  addModelClass(sh);
  addBakeFunctions(m);
  addOcclusionFunction(m);
}
