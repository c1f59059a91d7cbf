// evaluate_odometry(est, gt) and evaluate_map(gt, mesh): the figures of `lidarmesh evaluate
// odometry --json` and `evaluate map --json`, as dicts with the same keys.

#include <chrono>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "core/config_node.hpp"
#include "core/error.hpp"
#include "eval/map_metrics.hpp"
#include "eval/odometry_metrics.hpp"
#include "numpy_arrays.hpp"
#include "pipelines/evaluation/map_metrics_json.hpp"
#include "pipelines/evaluation/odometry_metrics_json.hpp"

namespace py = pybind11;

namespace lidarmesh::python {

namespace {

// Exactly what the CLI writes, through Python's json (NaN arrives as None, like null).
py::object toPython(const nlohmann::json& j) {
    return py::module_::import("json").attr("loads")(j.dump());
}

// A dict of MapMetricsConfig keys, checked like the CLI's --config file.
MapMetricsConfig mapConfigFrom(const py::object& config) {
    if (config.is_none()) return MapMetricsConfig{};
    YAML::Node node(YAML::NodeType::Map);
    for (const auto& [key, value] : py::dict(config)) {
        node[py::str(key).cast<std::string>()] = py::str(value).cast<std::string>();
    }
    return MapMetricsConfig::fromYaml(ConfigNode(node, "evaluate_map(config=...)", "", 0));
}

py::object evaluateOdometryArrays(const py::object& est, const py::object& gt) {
    Trajectory e, g;
    e.poses = posesFromObject(est, "est");
    g.poses = posesFromObject(gt, "gt");
    if (e.size() != g.size()) {
        throw DataError("est has " + std::to_string(e.size()) + " poses but gt has " +
                        std::to_string(g.size()));
    }
    PooledOdometryErrors p;
    {
        py::gil_scoped_release release;
        p = evaluateOdometryPooled({e}, {g});
    }
    return toPython(odometryReportJson(p, {g.size()}, {}));
}

py::object evaluateMapArrays(const py::array& gt, const py::object& model,
                             const py::object& config_dict) {
    const MapMetricsConfig config = mapConfigFrom(config_dict);
    const std::vector<Eigen::Vector3d> truth = pointsFromArray(gt, "gt");
    const bool is_mesh = py::isinstance<py::tuple>(model) || py::isinstance<py::list>(model);
    TriangleMesh mesh;
    std::vector<Eigen::Vector3d> cloud;
    if (is_mesh) {
        const py::sequence parts(model);
        if (parts.size() != 2) throw DataError("mesh: expected (vertices, triangles)");
        mesh.vertices = pointsFromArray(py::array::ensure(parts[0]), "mesh vertices");
        const auto tri =
            py::array_t<int, py::array::c_style | py::array::forcecast>::ensure(parts[1]);
        if (!tri || tri.ndim() != 2 || tri.shape(1) != 3) {
            throw DataError("mesh triangles: expected an M x 3 integer array");
        }
        for (py::ssize_t i = 0; i < tri.shape(0); ++i) {
            const Eigen::Vector3i t(tri.at(i, 0), tri.at(i, 1), tri.at(i, 2));
            if (t.minCoeff() < 0 || t.maxCoeff() >= static_cast<int>(mesh.vertices.size())) {
                throw DataError("mesh triangles: triangle " + std::to_string(i) +
                                " names a vertex outside 0.." +
                                std::to_string(mesh.vertices.size()));
            }
            mesh.triangles.push_back(t);
        }
        if (mesh.empty()) throw DataError("mesh has no faces; evaluate a point map as N x 3");
    } else {
        cloud = pointsFromArray(py::array::ensure(model), "cloud");
    }
    MapMetrics m;
    const auto start = std::chrono::steady_clock::now();
    {
        py::gil_scoped_release release;
        m = is_mesh ? evaluateMesh(mesh, truth, config) : evaluateMap(cloud, truth, config);
    }
    nlohmann::json j = {{"model_type", is_mesh ? "mesh" : "cloud"},
                        {"config", mapMetricsConfigJson(config)}};
    j.update(mapMetricsJson(m));
    j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return toPython(j);
}

}  // namespace

void bindEvaluation(py::module_& m) {
    m.def("evaluate_odometry", &evaluateOdometryArrays, py::arg("est"), py::arg("gt"),
          "KITTI t_err / r_err, ATE and RPE of N x 4 x 4 estimated poses against ground truth: "
          "the dict of `lidarmesh evaluate odometry --json`.");
    m.def("evaluate_map", &evaluateMapArrays, py::arg("gt"), py::arg("model"),
          py::arg("config") = py::none(),
          "Accuracy, completeness, Chamfer, F-score (and, of a mesh, doubled_surface_percent) of "
          "a mesh (vertices, triangles) or an N x 3 cloud against ground-truth points: the dict of "
          "`lidarmesh evaluate map --json`. "
          "config: MapMetricsConfig keys, e.g. {'mesh_samples': 100000}.");
}

}  // namespace lidarmesh::python
