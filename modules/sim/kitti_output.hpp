#pragma once
// The output folder of a simulated sequence, in the KITTI odometry layout (see
// simulate_sequence.hpp for the list of files). Poses, the world mesh and the ground-truth
// cloud are written in one frame, the sensor's pose at frame 0, as KITTI's are.

#include <cstddef>
#include <string>

#include "core/scan.hpp"
#include "core/se3.hpp"
#include "core/trajectory.hpp"
#include "core/triangle_mesh.hpp"
#include "sim/observed_surface.hpp"
#include "sim/simulation_config.hpp"

namespace lidarmesh::sim {

struct SimulationSummary;

class KittiOutput {
public:
    // Creates the folders. An earlier simulation in `dir` is replaced (its extra frames
    // would outlive it); a KITTI sequence that something else wrote there is a DataError.
    // `world_to_output` maps world coordinates to the output frame.
    KittiOutput(const std::string& dir, const SE3& world_to_output);

    void writeScan(std::size_t index, const Scan& scan) const;
    // World-frame sensor poses, one per frame: poses/00.txt (the first one the identity),
    // times.txt and calib.txt with the identity Tr.
    void writePoses(const Trajectory& world_poses) const;
    void writeWorld(const TriangleMesh& world_mesh) const;
    void writeGroundTruth(const GroundTruthCloud& world_cloud) const;
    void writeConfig(const SimulationConfig& config, const SimulationSummary& summary) const;

    // A world-frame pose in the output frame; frame 0's is the identity exactly.
    SE3 toOutput(const SE3& world_pose) const;

private:
    std::string root_, sequence_;
    SE3 world_to_output_;
};

}  // namespace lidarmesh::sim
