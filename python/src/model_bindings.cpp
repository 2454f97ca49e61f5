// envlight.sh.Model, envlight.sh.load and envlight.sh.save.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "arrays.h"
#include "bindings.h"
#include "envlight/core/atomic_file.h"
#include "envlight/core/error.h"
#include "envlight/core/text_file.h"
#include "envlight/sh/lights.h"
#include "model.h"

namespace envlight::python {

namespace {

py::object jsonLoads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

Model load(const std::filesystem::path& file) {
  const std::string path = file.string();
  const std::string text = readTextFile(path);
  Model model{sh::readShJson(text, path), {}};
  const py::dict j = jsonLoads(text);
  if (j.contains("report") && py::isinstance<py::dict>(j["report"]))
    model.report = j["report"].cast<py::dict>();
  return model;
}

void save(const Model& model, const std::filesystem::path& path) {
  const std::string text = sh::toShJson(model.file);
  py::gil_scoped_release release;
  writeTextFileAtomically(path.string(), text);
}

// A model from plain coefficients and, optionally, lights in lights.json's form (a list of
// light objects, docs/cli.md "lights.json") seen from `probe`.
Model fromCoefficients(const DoubleArray& coeffs, const py::object& lights,
                       const DoubleArray& probe) {
  Model model;
  model.file.model.residual = shFromArray(coeffs, "coeffs");
  if (probe.ndim() != 1 || probe.shape(0) != 3) throwUsageError("probe", "expected [x, y, z]");
  if (!lights.is_none()) {
    py::dict doc;
    doc["lights"] = lights;
    doc["probe_position"] = py::make_tuple(probe.at(0), probe.at(1), probe.at(2));
    const std::string text = py::str(py::module_::import("json").attr("dumps")(doc));
    glm::dvec3 p(0.0);
    model.file.model.lights = sh::parseLightsJson(text, "lights", p);
    model.file.model.probe = p;
  } else {
    model.file.model.probe = {probe.at(0), probe.at(1), probe.at(2)};
  }
  return model;
}

// Values of the model at each direction: irradiance or radiance.
py::array_t<double> evaluate(const Model& m, const DoubleArray& dirs, bool irradiance) {
  const std::vector<glm::dvec3> d = directionsFromArray(dirs, irradiance ? "normals" : "dirs");
  std::vector<glm::dvec3> values(d.size());
  {
    py::gil_scoped_release release;
    for (std::size_t k = 0; k < d.size(); ++k) {
      values[k] = irradiance ? m.file.model.irradiance(d[k]) : m.file.model.radiance(d[k]);
    }
  }
  return arrayFromVectors(values);
}

}  // namespace

Model modelOfBake(sh::ShFile file) {
  Model model{std::move(file), {}};
  model.report = jsonLoads(sh::toShJson(model.file))["report"].cast<py::dict>();
  return model;
}

void addModelClass(py::module_& m) {
  py::class_<Model>(m, "Model",
                    "The accurate lighting model of sh.json: SH of the residual environment plus\n"
                    "analytic lights evaluated exactly (sh/include/envlight/sh/sh_json.h).")
      .def(py::init(&fromCoefficients), py::arg("coeffs"), py::arg("lights") = py::none(),
           py::arg("probe") = py::make_tuple(0.0, 0.0, 0.0),
           "A model of radiance coefficients (n, 3) and, optionally, lights in lights.json's form.")
      .def_property_readonly("order", [](const Model& s) { return s.file.model.residual.order; })
      .def_property_readonly(
          "coefficients", [](const Model& s) { return arrayFromSh(s.file.combinedCoefficients()); },
          "Everything band-limited together (sh.json's \"coefficients\"): for plain-SH consumers.")
      .def_property_readonly(
          "residual", [](const Model& s) { return arrayFromSh(s.file.model.windowedResidual()); },
          "The windowed residual environment (sh.json's \"residual_coefficients\").")
      .def_property_readonly(
          "window", [](const Model& s) { return s.file.model.window; },
          "Per-band window factors applied to the residual (empty: none).")
      .def_property_readonly(
          "lights",
          [](const Model& s) -> py::object { return jsonLoads(sh::toShJson(s.file))["lights"]; },
          "The analytic lights, as sh.json lists them.")
      .def_property_readonly(
          "probe",
          [](const Model& s) { return arrayFromVectors({s.file.model.probe}).attr("reshape")(3); })
      .def_readonly("report", &Model::report, "The bake's report: sh.json's \"report\" fields.")
      .def(
          "irradiance", [](const Model& s, const DoubleArray& n) { return evaluate(s, n, true); },
          py::arg("normals"),
          "Irradiance (k, 3) at (k, 3) normals: SH of the residual plus exact lights.")
      .def(
          "radiance", [](const Model& s, const DoubleArray& d) { return evaluate(s, d, false); },
          py::arg("dirs"), "Radiance (k, 3) arriving from (k, 3) directions, lights exact.")
      .def("save", &save, py::arg("path"), "Writes sh.json (atomically: no half-written file).")
      .def(
          "to_json", [](const Model& s) { return sh::toShJson(s.file); }, "The sh.json text.")
      .def("__repr__", [](const Model& s) {
        return "envlight.sh.Model(order=" + std::to_string(s.file.model.residual.order) +
               ", lights=" + std::to_string(s.file.model.lights.size()) + ")";
      });
  m.def("load", &load, py::arg("path"),
        "Reads sh.json into a Model (Error naming the file and field).");
  m.def("save", &save, py::arg("model"), py::arg("path"), "Writes `model` as sh.json.");
  m.def(
      "irradiance", [](const Model& s, const DoubleArray& n) { return evaluate(s, n, true); },
      py::arg("model"), py::arg("normals"),
      "Irradiance of a Model: SH of the residual plus its lights, exact.");
}

}  // namespace envlight::python
