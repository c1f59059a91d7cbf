// The Python module lidarmesh._lidarmesh (imported by the package lidarmesh/__init__.py).

#include "bindings.hpp"
#include "core/version.hpp"

PYBIND11_MODULE(_lidarmesh, m) {
    m.doc() = "lidarmesh: LiDAR odometry and mesh mapping (PUMA, PPM and baselines)";
    m.attr("__version__") = LIDARMESH_VERSION;
    lidarmesh::python::bindErrors(m);
    lidarmesh::python::bindPipeline(m);
    lidarmesh::python::bindReaders(m);
    lidarmesh::python::bindEvaluation(m);
}
