// The scan readers: read_scan(path) for one file, KittiSequence(root, sequence) for a KITTI
// sequence (or the simulator's output), iterable of (points, pose or None).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "io/kitti_sequence.hpp"
#include "io/scan_file.hpp"
#include "numpy_arrays.hpp"

namespace py = pybind11;

namespace lidarmesh::python {

namespace {

Frame readFrame(const KittiSequence& sequence, py::ssize_t index) {
    const auto n = static_cast<py::ssize_t>(sequence.size());
    if (index < 0) index += n;
    if (index < 0 || index >= n) throw py::index_error("frame " + std::to_string(index));
    py::gil_scoped_release release;
    return sequence.read(static_cast<std::size_t>(index));
}

py::object poseOrNone(const std::optional<SE3>& pose) {
    return pose ? py::object(poseToArray(*pose)) : py::object(py::none());
}

}  // namespace

void bindReaders(py::module_& m) {
    m.def(
        "read_scan",
        [](const std::string& path) {
            Scan scan;
            {
                py::gil_scoped_release release;
                scan = readScanFile(path);
            }
            return rowsToArray(std::move(scan.points));
        },
        py::arg("path"), "The points (N x 3 float64) of a .bin (KITTI), .ply or .pcd scan.");

    py::class_<KittiSequence>(m, "KittiSequence",
                              "A KITTI odometry sequence: iterating gives (points, pose or "
                              "None), the pose in the LiDAR frame relative to the first frame.")
        .def(py::init<const std::string&, const std::string&, const std::string&>(),
             py::arg("root"), py::arg("sequence") = "", py::arg("poses") = "")
        .def("__len__", &KittiSequence::size)
        .def("__getitem__",
             [](const KittiSequence& s, py::ssize_t i) {
                 Frame f = readFrame(s, i);
                 return py::make_tuple(rowsToArray(std::move(f.scan.points)),
                                       poseOrNone(f.ground_truth));
             })
        .def(
            "times",
            [](const KittiSequence& s, py::ssize_t i) -> py::object {
                Frame f = readFrame(s, i);
                if (!f.scan.hasTimes()) return py::none();
                return vectorToArray(std::move(f.scan.times));
            },
            py::arg("index"), "per-point seconds since the sweep start, or None")
        .def_property_readonly(
            "ground_truth",
            [](const KittiSequence& s) -> py::object {
                if (!s.groundTruth()) return py::none();
                return posesToArray(s.groundTruth()->poses);
            },
            "N x 4 x 4 LiDAR-frame poses, or None")
        .def("__repr__", &KittiSequence::description);
}

}  // namespace lidarmesh::python
