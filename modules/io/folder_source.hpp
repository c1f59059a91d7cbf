#pragma once
// A folder of scan files (.bin KITTI, .ply, .pcd), one frame per file in name order, with
// optional LiDAR-frame ground truth.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "io/scan_source.hpp"

namespace lidarmesh {

class FolderSource : public ScanSource {
  public:
    // `poses_file`: KITTI (12 columns) or TUM (8 columns) poses in the LiDAR frame, one per
    // scan. DataError if the folder holds no scans or the pose count differs from the scan count.
    explicit FolderSource(const std::string& folder, const std::string& poses_file = "");

    std::size_t size() const override { return files_.size(); }
    Frame read(std::size_t index) const override;
    const std::optional<Trajectory>& groundTruth() const override { return ground_truth_; }
    std::string description() const override;

  private:
    std::string folder_;
    std::vector<std::string> files_;  // sorted by name
    std::optional<Trajectory> ground_truth_;
    std::string poses_file_;
};

}  // namespace lidarmesh
