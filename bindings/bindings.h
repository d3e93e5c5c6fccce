#pragma once
// Each binding file adds one area of the library to the module; module.cpp calls them in order.
#include <pybind11/pybind11.h>

void bind_approximation(pybind11::module_& module);
