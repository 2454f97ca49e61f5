// envlight.bake and envlight.load_environment.
#include <pybind11/stl.h>

#include "arrays.h"
#include "bake_choice.h"
#include "bindings.h"
#include "envlight/core/error.h"
#include "envlight/sh/hygiene.h"
#include "model.h"

namespace envlight::python {

namespace {

// A path (str or os.PathLike) loaded as `envlight bake` loads it, or an H x W x 3 array
// cleaned by the same policy (negatives clamped, NaN/Inf an error unless fixed).
cli::EnvironmentInput environmentOf(const py::object& source, bool fixNonFinite,
                                    std::string& name) {
  cli::EnvironmentInput env;
  if (py::isinstance<py::str>(source) || py::hasattr(source, "__fspath__")) {
    name = py::str(py::module_::import("os").attr("fspath")(source));
    py::gil_scoped_release release;
    env = cli::loadEnvironment(name, fixNonFinite);
    return env;
  }
  name = "image";
  if (!py::isinstance<py::array>(source) && !py::isinstance<py::sequence>(source)) {
    throwUsageError("source", "expected a file path or an H x W x 3 array");
  }
  env.image = imageFromArray(source.cast<FloatArray>(), name, false);
  const sh::HygieneReport r = sh::sanitiseEnvironment(env.image, name, fixNonFinite);
  env.clampedNegatives = r.clampedNegatives;
  env.clampedEnergyShare = r.clampedEnergyShare;
  if (const std::string d = sh::describe(r); !d.empty()) env.notes.push_back(name + ": " + d);
  return env;
}

void warnAll(const std::vector<std::string>& notes) {
  for (const std::string& note : notes) {
    // -W error turns the warning into an exception, which is then the call's result.
    if (PyErr_WarnEx(PyExc_UserWarning, note.c_str(), 2) < 0) throw py::error_already_set();
  }
}

Model bake(const py::object& source, const py::object& order, const py::object& extractLights,
           const py::object& tolerance, const std::string& window, int normals, bool fixNonFinite) {
  // Checked before the map is read, as the CLI does, with the CLI's errors word for word.
  const cli::BakeChoice choice = cli::parseBakeChoice(py::str(order), py::str(extractLights),
                                                      py::str(tolerance), window, normals);
  std::string name;
  cli::EnvironmentInput env = environmentOf(source, fixNonFinite, name);
  sh::ShFile file;
  {
    py::gil_scoped_release release;
    file = cli::bakeLoadedMap(env, name, choice).file;
  }
  Model model = modelOfBake(std::move(file));
  py::list notes;
  for (const std::string& note : env.notes) notes.append(note);
  model.report["notes"] = notes;
  return model;
}

py::array_t<float> loadEnvironment(const py::object& path, bool fixNonFinite) {
  std::string name;
  cli::EnvironmentInput env =
      environmentOf(py::module_::import("os").attr("fspath")(path), fixNonFinite, name);
  warnAll(env.notes);
  return arrayTakingOver(std::move(env.image));
}

}  // namespace

void addBakeFunctions(py::module_& m) {
  m.def("bake", &bake, py::arg("source"), py::arg("order") = "auto",
        py::arg("extract_lights") = "auto", py::arg("tolerance") = 0.01, py::arg("window") = "auto",
        py::arg("normals") = 1024, py::arg("fix_nonfinite") = false,
        "Bakes an environment -- a file path (lat-long or cubemap, as `envlight bake` reads it)\n"
        "or an H x W x 3 float32 lat-long array -- into an envlight.sh.Model, as `envlight bake`\n"
        "does: order an integer or 'auto' (the smallest within `tolerance`, up to 8),\n"
        "extract_lights 0..16 or 'auto' (up to 4), tolerance the mean irradiance error (the max\n"
        "within 5x), measured at `normals` normals against the exact integral of the map (the\n"
        "fast reference, as `envlight bake --reference fast` measures it). The model's\n"
        "report is sh.json's \"report\", plus \"notes\" (what the input policy changed).");
  m.def("load_environment", &loadEnvironment, py::arg("path"), py::arg("fix_nonfinite") = false,
        "Reads an environment map as `envlight bake` does, into an H x W x 3 float32 lat-long\n"
        "array: cubemaps resampled, negative values clamped to zero (a UserWarning says how\n"
        "many), NaN/Inf an InputError unless fix_nonfinite.");
}

}  // namespace envlight::python
