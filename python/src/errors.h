// envlight::Error raised in Python as envlight.UsageError, envlight.InputError or
// envlight.Error (python/envlight/_errors.py), with the message the CLI prints after
// "envlight: error: " (cli/main.cpp): "<subject>: <what>", or "<what>" with no subject.
#pragma once

#include <pybind11/pybind11.h>

namespace envlight::python {

void registerErrors(pybind11::module_& m);

}  // namespace envlight::python
