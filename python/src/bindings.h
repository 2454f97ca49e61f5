// The parts of the module, each adding its functions (module.cpp calls them in order).
#pragma once

#include <pybind11/pybind11.h>

namespace envlight::python {

void addShFunctions(pybind11::module_& sh);       // sh_bindings.cpp
void addModelClass(pybind11::module_& sh);        // model_bindings.cpp
void addBakeFunctions(pybind11::module_& m);      // bake_bindings.cpp
void addOcclusionFunction(pybind11::module_& m);  // occlusion_bindings.cpp

}  // namespace envlight::python
