#pragma once
// A simulated sequence in the KITTI odometry layout: sequences/00/velodyne/*.bin with the
// timestamps/ and pixels/ sidecars, calib.txt (identity Tr), times.txt and poses/00.txt.

#include "sim/sequence_output.hpp"

namespace lidarmesh::sim {

class KittiOutput : public SequenceOutput {
public:
    // Creates the folders. An earlier simulation in `dir` is replaced (its extra frames
    // would outlive it); a KITTI sequence that something else wrote there is a DataError.
    KittiOutput(const std::string& dir, const SE3& world_to_output);

    void writeScan(std::size_t index, const Scan& scan) override;
    // poses/00.txt (the first one the identity), times.txt and calib.txt with the identity Tr.
    void writePoses(const Trajectory& world_poses) override;

private:
    std::string sequence_;
};

}  // namespace lidarmesh::sim
