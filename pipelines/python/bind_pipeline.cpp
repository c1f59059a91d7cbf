// lidarmesh.Pipeline: the odometry-and-mapping pipeline of `lidarmesh run`, fed frame by frame
// from Python. The GIL is released while a frame is registered and while the map is meshed.

#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "core/config_node.hpp"
#include "core/error.hpp"
#include "numpy_arrays.hpp"
#include "pipelines/odometry/odometry_pipeline.hpp"

namespace py = pybind11;

namespace lidarmesh::python {

namespace {

// A path to a YAML file (with `base:` layers, like `lidarmesh run --config`), or YAML text.
PipelineConfig loadConfig(const std::string& path_or_yaml) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(path_or_yaml, ec)) {
        return PipelineConfig::load(path_or_yaml);
    }
    if (path_or_yaml.find_first_of(":\n{") == std::string::npos) {
        throw ConfigError(path_or_yaml + ": no such configuration file (and not YAML text)");
    }
    return PipelineConfig::fromYaml(ConfigNode::parse(path_or_yaml, "<yaml text>"));
}

class Pipeline {
public:
    explicit Pipeline(const std::string& config) : pipeline_(loadConfig(config)) {}

    py::array_t<double> registerFrame(const py::array& points, const py::object& times,
                                      const py::object& ground_truth) {
        Scan scan;
        scan.points = pointsFromArray(points, "points");
        if (!times.is_none()) {
            scan.times = valuesFromArray(py::array::ensure(times), scan.size(), "times");
        }
        std::optional<SE3> given;
        if (!ground_truth.is_none()) {
            given = poseFromArray(py::array::ensure(ground_truth), "ground_truth");
        }
        FrameResult result;
        {
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(mutex_);
            result = pipeline_.processFrame(scan, given);
        }
        timings_.push_back(result.timings);
        statuses_.push_back(toString(result.status));
        return poseToArray(result.pose);
    }

    // Seconds per stage and frame, as timings.csv has them (0 where a stage did not run).
    py::dict timings() const {
        py::dict out;
        std::vector<double> total;
        for (const auto& stage : OdometryPipeline::stageNames()) {
            std::vector<double> seconds;
            for (const auto& t : timings_) seconds.push_back(t.get(stage));
            out[py::str(stage)] = vectorToArray(std::move(seconds));
        }
        for (const auto& t : timings_) total.push_back(t.total());
        out["total"] = vectorToArray(std::move(total));
        return out;
    }

    // Finishes the map as `lidarmesh run` does after the last frame, then returns its mesh.
    py::tuple mesh() {
        std::optional<TriangleMesh> mesh;
        {
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(mutex_);
            pipeline_.map().finish();
            mesh = pipeline_.map().mesh();
        }
        if (!mesh) {
            throw ConfigError("map '" + mapType() +
                              "' is not a mesh; its points are Pipeline.cloud()");
        }
        return py::make_tuple(rowsToArray(std::move(mesh->vertices)),
                              rowsToArray(std::move(mesh->triangles)));
    }

    // The map as points (N x 3), after finishing it, for point and surfel maps.
    py::array_t<double> cloud() {
        std::optional<PointCloud> cloud;
        {
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(mutex_);
            pipeline_.map().finish();
            cloud = pipeline_.map().cloud();
        }
        if (!cloud) throw ConfigError("map '" + mapType() + "' has no points; use Pipeline.mesh()");
        return rowsToArray(std::move(cloud->points));
    }

    std::string mapType() const {
        return pipeline_.resolvedConfig()["map"]["type"].as<std::string>();
    }
    std::string resolvedYaml() const {
        YAML::Emitter e;
        e << pipeline_.resolvedConfig();
        return e.c_str();
    }
    std::vector<SE3> poses() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return pipeline_.poses();
    }
    const std::vector<std::string>& statuses() const { return statuses_; }

private:
    // Without the GIL, two Python threads could otherwise step the one pipeline at once.
    mutable std::mutex mutex_;
    OdometryPipeline pipeline_;
    std::vector<FrameTimings> timings_;
    std::vector<std::string> statuses_;
};

}  // namespace

void bindPipeline(py::module_& m) {
    py::class_<Pipeline>(m, "Pipeline",
                         "The pipeline of `lidarmesh run`, from a YAML file path or YAML text.")
        .def(py::init<const std::string&>(), py::arg("config"))
        .def("register_frame", &Pipeline::registerFrame, py::arg("points"),
             py::arg("times") = py::none(), py::arg("ground_truth") = py::none(),
             "Registers one scan (N x 3 float32/float64, sensor frame; times: seconds since "
             "the sweep start, one per point) and integrates it into the map. Returns its "
             "4 x 4 pose (sensor to world, the first frame is the origin).")
        .def_property_readonly(
            "poses", [](const Pipeline& p) { return posesToArray(p.poses()); },
            "N x 4 x 4 poses of the frames so far")
        .def_property_readonly("statuses", &Pipeline::statuses,
                               "tracking status per frame (first, tracked, lost, ...)")
        .def_property_readonly("timings", &Pipeline::timings,
                               "{stage: seconds per frame}, with 'total'")
        .def_property_readonly("resolved_config", &Pipeline::resolvedYaml,
                               "the configuration with every default filled in (YAML)")
        .def("mesh", &Pipeline::mesh, "(vertices N x 3 float64, triangles M x 3 int32)")
        .def("cloud", &Pipeline::cloud, "the map's points, N x 3 float64");
}

}  // namespace lidarmesh::python
