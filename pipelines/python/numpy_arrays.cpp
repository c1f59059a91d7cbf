#include "numpy_arrays.hpp"

#include <cmath>

#include "core/error.hpp"

namespace lidarmesh::python {

namespace {
std::string shapeOf(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s + (a.ndim() == 1 ? ",)" : ")");
}
using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
}  // namespace

py::array_t<double> vectorToArray(std::vector<double>&& values) {
    auto* owner = new std::vector<double>(std::move(values));
    py::capsule free(owner, [](void* p) { delete static_cast<std::vector<double>*>(p); });
    return py::array_t<double>({static_cast<py::ssize_t>(owner->size())},
                               {py::ssize_t{sizeof(double)}},
                               owner->empty() ? nullptr : owner->data(), free);
}

std::vector<Eigen::Vector3d> pointsFromArray(const py::array& array, const std::string& what) {
    if (array.ndim() != 2 || array.shape(1) != 3) {
        throw DataError(what + ": expected an N x 3 array of points, got shape " + shapeOf(array));
    }
    // float32 widens to float64 exactly, as the scan readers do.
    const Doubles a = Doubles::ensure(array);
    if (!a) throw DataError(what + ": expected a float32 or float64 array");
    const auto v = a.unchecked<2>();
    std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(v.shape(0)));
    for (py::ssize_t i = 0; i < v.shape(0); ++i) {
        points[i] = {v(i, 0), v(i, 1), v(i, 2)};
        if (!points[i].allFinite()) {
            throw DataError(what + ": point " + std::to_string(i) + " is not finite");
        }
    }
    return points;
}

std::vector<double> valuesFromArray(const py::array& array, std::size_t count,
                                    const std::string& what) {
    const Doubles a = Doubles::ensure(array);
    if (!a || a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != count) {
        throw DataError(what + ": expected " + std::to_string(count) +
                        " values (one per point), got shape " + shapeOf(array));
    }
    std::vector<double> out(a.data(), a.data() + count);
    for (std::size_t i = 0; i < count; ++i) {
        if (!std::isfinite(out[i])) {
            throw DataError(what + ": value " + std::to_string(i) + " is not finite");
        }
    }
    return out;
}

py::array_t<double> poseToArray(const SE3& pose) {
    py::array_t<double> out({4, 4});
    const Eigen::Matrix4d T = pose.matrix();
    auto v = out.mutable_unchecked<2>();
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) v(r, c) = T(r, c);
    }
    return out;
}

SE3 poseFromArray(const py::array& array, const std::string& what) {
    const Doubles a = Doubles::ensure(array);
    if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4) {
        throw DataError(what + ": expected a 4 x 4 pose, got shape " + shapeOf(array));
    }
    Eigen::Matrix4d T;
    const auto v = a.unchecked<2>();
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) T(r, c) = v(r, c);
    }
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    if (!T.allFinite() || T.row(3) != Eigen::RowVector4d(0, 0, 0, 1) ||
        !(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-6)) {
        throw DataError(what + ": not a rigid transform (rotation, translation; 0 0 0 1)");
    }
    return SE3(T);
}

std::vector<SE3> posesFromObject(const py::object& object, const std::string& what) {
    std::vector<SE3> poses;
    // A sequence of 4 x 4 arrays, or an N x 4 x 4 array (which iterates over its first axis).
    std::size_t i = 0;
    for (const py::handle item : object) {
        poses.push_back(
            poseFromArray(py::array::ensure(item), what + "[" + std::to_string(i++) + "]"));
    }
    return poses;
}

py::array_t<double> posesToArray(const std::vector<SE3>& poses) {
    py::array_t<double> out(
        {static_cast<py::ssize_t>(poses.size()), py::ssize_t{4}, py::ssize_t{4}});
    auto v = out.mutable_unchecked<3>();
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const Eigen::Matrix4d T = poses[i].matrix();
        for (int r = 0; r < 4; ++r) {
            for (int c = 0; c < 4; ++c) v(static_cast<py::ssize_t>(i), r, c) = T(r, c);
        }
    }
    return out;
}

}  // namespace lidarmesh::python
