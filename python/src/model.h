// envlight.sh.Model: the accurate lighting model of sh.json (sh/include/envlight/sh/sh_json.h)
// -- SH of the residual environment, its window, analytic lights evaluated exactly -- with
// the bake report as a dict of sh.json's "report" fields.
#pragma once

#include <pybind11/pybind11.h>

#include "envlight/sh/sh_json.h"

namespace envlight::python {

struct Model {
  sh::ShFile file;
  pybind11::dict report;  // sh.json's "report" (empty for a model built from coefficients)
};

// The model of a bake, its report taken from the sh.json it would write.
Model modelOfBake(sh::ShFile file);

}  // namespace envlight::python
