#pragma once
// Between numpy arrays and lidarmesh's containers. Outgoing arrays take over the vector they
// view (no copy: a capsule owns it). Incoming points are copied once, into the Scan's
// std::vector<Eigen::Vector3d> that the pipeline's stages read.

#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <Eigen/Core>

#include "core/se3.hpp"

namespace lidarmesh::python {

namespace py = pybind11;

// An N x K array viewing `rows` (moved into the array's owner).
template <class Scalar, int K>
py::array_t<Scalar> rowsToArray(std::vector<Eigen::Matrix<Scalar, K, 1>>&& rows) {
    using Rows = std::vector<Eigen::Matrix<Scalar, K, 1>>;
    static_assert(sizeof(typename Rows::value_type) == K * sizeof(Scalar), "rows are packed");
    auto* owner = new Rows(std::move(rows));
    py::capsule free(owner, [](void* p) { delete static_cast<Rows*>(p); });
    const py::ssize_t n = static_cast<py::ssize_t>(owner->size());
    return py::array_t<Scalar>({n, py::ssize_t{K}},
                               {py::ssize_t{sizeof(Scalar) * K}, py::ssize_t{sizeof(Scalar)}},
                               owner->empty() ? nullptr : owner->front().data(), free);
}

// A 1-D array viewing `values` (moved into the array's owner).
py::array_t<double> vectorToArray(std::vector<double>&& values);

// N x 3 points (float32 or float64, any strides); DataError naming `what` unless the shape is
// N x 3 and every value is finite.
std::vector<Eigen::Vector3d> pointsFromArray(const py::array& array, const std::string& what);
// One value per point; DataError unless it has `count` finite values.
std::vector<double> valuesFromArray(const py::array& array, std::size_t count,
                                    const std::string& what);

py::array_t<double> poseToArray(const SE3& pose);
// A 4 x 4 rigid transform (the last row 0 0 0 1, the rotation orthonormal within 1e-6).
SE3 poseFromArray(const py::array& array, const std::string& what);
// N x 4 x 4, from an array or a sequence of 4 x 4 arrays.
std::vector<SE3> posesFromObject(const py::object& object, const std::string& what);
py::array_t<double> posesToArray(const std::vector<SE3>& poses);

}  // namespace lidarmesh::python
