#include "sim/sequence_output.hpp"

#include <cstdio>
#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/mesh_io.hpp"
#include "io/point_cloud_io.hpp"
#include "io/point_layout.hpp"
#include "sim/bag_output.hpp"
#include "sim/kitti_output.hpp"
#include "sim/simulate_sequence.hpp"

namespace lidarmesh::sim {

namespace fs = std::filesystem;

namespace {

YAML::Node summaryYaml(const SimulationSummary& s) {
    YAML::Node n(YAML::NodeType::Map);
    n["frames"] = s.frames;
    n["points"] = s.points;
    n["static_triangles"] = s.static_triangles;
    n["moving_objects"] = s.moving_objects;
    n["ground_truth_points"] = s.ground_truth_points;
    char length[32];
    std::snprintf(length, sizeof length, "%.3f", s.path_length);
    n["path_length_m"] = length;
    return n;
}

}  // namespace

OutputOptions OutputOptions::resolved(const SimulationConfig& config) const {
    if (format != "kitti" && format != "bag") {
        throw ConfigError("--format '" + format + "': valid: kitti, bag");
    }
    OutputOptions out = *this;
    if (format != "bag") return out;
    const bool times = config.isLidar() && config.lidar.motion_distortion;
    if (out.bag_layout.empty()) out.bag_layout = times ? "velodyne" : "xyzi";
    const PointLayout layout = parsePointLayout(out.bag_layout);
    if (hasPointTimes(layout) && !times) {
        throw ConfigError("--bag-layout " + out.bag_layout +
                          " carries per-point times, and the scans have none; simulate them "
                          "with --motion-distortion (a LiDAR), or use --bag-layout xyzi");
    }
    if (out.bag_topic.empty() || out.bag_topic[0] != '/') {
        throw ConfigError("--bag-topic '" + out.bag_topic + "': a topic starts with '/'");
    }
    return out;
}

SequenceOutput::SequenceOutput(std::string dir, const SE3& world_to_output)
    : root_(std::move(dir)), world_to_output_(world_to_output) {}

SE3 SequenceOutput::toOutput(const SE3& world_pose) const { return world_to_output_ * world_pose; }

Trajectory SequenceOutput::toOutput(const Trajectory& world_poses) const {
    Trajectory out;
    out.stamps = world_poses.stamps;
    for (std::size_t i = 0; i < world_poses.size(); ++i) {
        // The first pose is the identity by definition, not up to rounding.
        out.poses.push_back(i == 0 ? SE3::identity() : toOutput(world_poses.poses[i]));
    }
    return out;
}

void SequenceOutput::writeWorld(const TriangleMesh& world_mesh) const {
    TriangleMesh mesh = world_mesh;
    for (auto& v : mesh.vertices) v = world_to_output_ * v;
    writePly((fs::path(root_) / "world.ply").string(), mesh);
}

void SequenceOutput::writeGroundTruth(const GroundTruthCloud& world_cloud) const {
    std::vector<Eigen::Vector3d> points(world_cloud.points.size()), normals(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        points[i] = world_to_output_ * world_cloud.points[i];
        normals[i] = world_to_output_.rotation() * world_cloud.normals[i];
    }
    writePointCloudPly((fs::path(root_) / "ground_truth.ply").string(), points, &normals);
}

void SequenceOutput::writeConfig(const SimulationConfig& config,
                                 const SimulationSummary& summary) const {
    YAML::Node doc = config.resolvedYaml();
    doc["summary"] = summaryYaml(summary);
    YAML::Emitter yaml;
    yaml << doc;
    writeTextFile((fs::path(root_) / "simulation.yaml").string(),
                  "# lidarmesh simulate: the configuration of this sequence. Run it again with\n"
                  "#   lidarmesh simulate --config simulation.yaml --out DIR\n" +
                      std::string(yaml.c_str()) + "\n");
}

std::unique_ptr<SequenceOutput> makeSequenceOutput(const OutputOptions& options,
                                                   const std::string& dir,
                                                   const SE3& world_to_output) {
    if (options.format == "bag") {
        return std::make_unique<BagOutput>(dir, world_to_output, options);
    }
    return std::make_unique<KittiOutput>(dir, world_to_output);
}

}  // namespace lidarmesh::sim
