#pragma once
// The scan of a run's frame, in the map's frame, for the page to draw over the mesh: read from
// the data the run's run.json names (data_path, sequence, topic, frames), placed at the frame's
// pose from poses.txt. The request names a frame number only, never a path. A run in progress
// (no run.json yet) or one whose data has moved has no scans: DataError saying so.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace lidarmesh {
class ScanSource;
}

namespace lidarmesh::view {

class RunScans {
public:
    explicit RunScans(std::filesystem::path run);
    ~RunScans();

    // Frame `frame` of the run (0 = its first), at most `max_points` of its points (every k-th),
    // in the map's frame.
    std::vector<Eigen::Vector3d> scan(std::size_t frame, std::size_t max_points);

private:
    std::filesystem::path run_;
    std::mutex mutex_;
    std::unique_ptr<ScanSource> source_;
    std::size_t first_ = 0;
};

}  // namespace lidarmesh::view
