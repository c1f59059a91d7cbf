#pragma once
// The parts of the Python module `lidarmesh`, one file each; module.cpp calls them in order.

#include <pybind11/pybind11.h>

namespace lidarmesh::python {

void bindErrors(pybind11::module_& m);
void bindPipeline(pybind11::module_& m);
void bindReaders(pybind11::module_& m);
void bindEvaluation(pybind11::module_& m);

}  // namespace lidarmesh::python
