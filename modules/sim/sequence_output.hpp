#pragma once
// The output folder of a simulated sequence (see simulate_sequence.hpp for the files): the
// scans and poses in one format - the KITTI odometry layout (KittiOutput) or a ROS 1 bag
// (BagOutput) - and beside them the world mesh, the ground-truth cloud and simulation.yaml.
// Poses, the world mesh and the ground-truth cloud are written in one frame, the sensor's pose
// at frame 0, as KITTI's are.

#include <cstddef>
#include <memory>
#include <string>

#include "core/scan.hpp"
#include "core/se3.hpp"
#include "core/trajectory.hpp"
#include "core/triangle_mesh.hpp"
#include "sim/observed_surface.hpp"
#include "sim/simulation_config.hpp"

namespace lidarmesh::sim {

struct SimulationSummary;

// How `simulate` writes the scans: --format, --bag-layout, --bag-topic.
struct OutputOptions {
    std::string format = "kitti";  // kitti | bag
    // bag: a point layout (io/point_layout.hpp); "" = velodyne when the scans have per-point
    // times (motion distortion), xyzi when they have none.
    std::string bag_layout;
    std::string bag_topic = "/points";

    // The options with the layout resolved for `config`; ConfigError for an unknown format or
    // layout, or a layout with per-point times for scans without them.
    OutputOptions resolved(const SimulationConfig& config) const;
};

class SequenceOutput {
public:
    // `world_to_output` maps world coordinates to the output frame.
    SequenceOutput(std::string dir, const SE3& world_to_output);
    virtual ~SequenceOutput() = default;

    // Frames in order, 0, 1, 2, ...
    virtual void writeScan(std::size_t index, const Scan& scan) = 0;
    // World-frame sensor poses, one per frame, after the last scan; the first output pose is
    // the identity. Completes the scans' output.
    virtual void writePoses(const Trajectory& world_poses) = 0;

    void writeWorld(const TriangleMesh& world_mesh) const;
    void writeGroundTruth(const GroundTruthCloud& world_cloud) const;
    void writeConfig(const SimulationConfig& config, const SimulationSummary& summary) const;

    // A world-frame pose in the output frame; frame 0's is the identity exactly.
    SE3 toOutput(const SE3& world_pose) const;
    // The poses in the output frame, the first the identity exactly; stamps kept.
    Trajectory toOutput(const Trajectory& world_poses) const;

protected:
    std::string root_;

private:
    SE3 world_to_output_;
};

// KittiOutput or BagOutput, as `options` (resolved) say. An earlier simulation in `dir` is
// replaced; scans that something else wrote there are a DataError.
std::unique_ptr<SequenceOutput> makeSequenceOutput(const OutputOptions& options,
                                                   const std::string& dir,
                                                   const SE3& world_to_output);

}  // namespace lidarmesh::sim
