#pragma once
// A run's data as the page shows it beside the run's own files: the scan of a frame, in the
// map's frame, and the ground-truth positions. Read from the data the run's run.json names
// (data_path, sequence, topic, frames), or for a run in progress, which has no run.json yet,
// from the data given to `lidarmesh view --data DIR --sequence NN`. The request names a
// frame number only, never a path. Without either, or if the data has moved: DataError.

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
    // `data`, `sequence`: the data of a run in progress (empty: none).
    RunScans(std::filesystem::path run, std::string data, std::string sequence);
    ~RunScans();

    // Frame `frame` of the run (0 = its first), at most `max_points` of its points (every k-th),
    // in the map's frame.
    std::vector<Eigen::Vector3d> scan(std::size_t frame, std::size_t max_points);

    // The ground truth's positions relative to the run's first frame (as ground_truth.txt
    // has them), for `frames` frames; empty if the data has none.
    std::vector<double> groundTruth(std::size_t frames);

    // The folder the data is in (where the simulator writes ground_truth.ply).
    std::filesystem::path dataFolder();

private:
    ScanSource& open();  // with mutex_ held

    std::string data_, sequence_;
    std::filesystem::path run_;
    std::mutex mutex_;
    std::unique_ptr<ScanSource> source_;
    std::size_t first_ = 0;
};

}  // namespace lidarmesh::view
