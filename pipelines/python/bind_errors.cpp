// lidarmesh's typed errors as Python exceptions with the CLI's messages: Error (a
// RuntimeError), and its subclasses ConfigError and DataError.

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "core/error.hpp"

namespace py = pybind11;

namespace lidarmesh::python {

void bindErrors(py::module_& m) {
    // pybind11 tries the translators last-registered first, so the subclasses come after Error.
    const auto error = py::register_exception<Error>(m, "Error", PyExc_RuntimeError);
    py::register_exception<ConfigError>(m, "ConfigError", error.ptr());
    py::register_exception<DataError>(m, "DataError", error.ptr());
}

}  // namespace lidarmesh::python
