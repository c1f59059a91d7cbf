#include "sim/kitti_output.hpp"

#include <cstdio>
#include <filesystem>

#include <yaml-cpp/yaml.h>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/kitti_sequence.hpp"
#include "io/mesh_io.hpp"
#include "io/point_cloud_io.hpp"
#include "io/trajectory_io.hpp"
#include "sim/simulate_sequence.hpp"

namespace lidarmesh::sim {

namespace fs = std::filesystem;

namespace {

void writeText(const std::string& path, const std::string& text) {
    AtomicFile file(path);
    file.stream() << text;
    file.commit();
}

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

KittiOutput::KittiOutput(const std::string& dir, const SE3& world_to_output)
    : root_(dir),
      sequence_((fs::path(dir) / "sequences" / "00").string()),
      world_to_output_(world_to_output) {
    std::error_code ec;
    if (fs::exists(fs::path(sequence_) / "velodyne")) {
        if (!fs::exists(fs::path(root_) / "simulation.yaml")) {
            throw DataError(dir +
                            " already holds a KITTI sequence 00 that lidarmesh simulate "
                            "did not write; choose another output folder");
        }
        for (const char* sub : {"velodyne", "timestamps", "pixels", "image_size.txt"}) {
            fs::remove_all(fs::path(sequence_) / sub, ec);
        }
    }
    fs::create_directories(fs::path(root_) / "poses", ec);
    fs::create_directories(sequence_, ec);
    if (ec) throw DataError(dir + ": cannot create the output folders: " + ec.message());
}

SE3 KittiOutput::toOutput(const SE3& world_pose) const { return world_to_output_ * world_pose; }

void KittiOutput::writeScan(std::size_t index, const Scan& scan) const {
    writeKittiScan(sequence_, index, scan);
}

void KittiOutput::writePoses(const Trajectory& world_poses) const {
    Trajectory out;
    out.stamps = world_poses.stamps;
    for (std::size_t i = 0; i < world_poses.size(); ++i) {
        // The first pose is the identity by definition, not up to rounding.
        out.poses.push_back(i == 0 ? SE3::identity() : toOutput(world_poses.poses[i]));
    }
    writeKittiPoses((fs::path(root_) / "poses" / "00.txt").string(), out);
    // The LiDAR is KITTI's "camera": poses/00.txt is in the LiDAR frame.
    writeText(sequence_ + "/calib.txt", "Tr: 1 0 0 0 0 1 0 0 0 0 1 0\n");
    std::string times;
    char line[32];
    for (const double stamp : world_poses.stamps) {
        std::snprintf(line, sizeof line, "%e\n", stamp);
        times += line;
    }
    writeText(sequence_ + "/times.txt", times);
}

void KittiOutput::writeWorld(const TriangleMesh& world_mesh) const {
    TriangleMesh mesh = world_mesh;
    for (auto& v : mesh.vertices) v = world_to_output_ * v;
    writePly((fs::path(root_) / "world.ply").string(), mesh);
}

void KittiOutput::writeGroundTruth(const GroundTruthCloud& world_cloud) const {
    std::vector<Eigen::Vector3d> points(world_cloud.points.size()), normals(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        points[i] = world_to_output_ * world_cloud.points[i];
        normals[i] = world_to_output_.rotation() * world_cloud.normals[i];
    }
    writePointCloudPly((fs::path(root_) / "ground_truth.ply").string(), points, &normals);
}

void KittiOutput::writeConfig(const SimulationConfig& config,
                              const SimulationSummary& summary) const {
    YAML::Node doc = config.resolvedYaml();
    doc["summary"] = summaryYaml(summary);
    YAML::Emitter yaml;
    yaml << doc;
    writeText((fs::path(root_) / "simulation.yaml").string(),
              "# lidarmesh simulate: the configuration of this sequence. Run it again with\n"
              "#   lidarmesh simulate --config simulation.yaml --out DIR\n" +
                  std::string(yaml.c_str()) + "\n");
}

}  // namespace lidarmesh::sim
