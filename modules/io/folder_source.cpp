#include "io/folder_source.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "core/error.hpp"
#include "io/detail/files.hpp"
#include "io/scan_file.hpp"
#include "io/trajectory_io.hpp"

namespace lidarmesh {

namespace fs = std::filesystem;

namespace {

constexpr double kFramePeriod = 0.1;  // assumed when the poses carry no stamps (10 Hz)

bool isScanFile(const fs::path& path) {
    const std::string ext = io_detail::extensionOf(path.string());
    return ext == ".bin" || ext == ".ply" || ext == ".pcd";
}

}  // namespace

FolderSource::FolderSource(const std::string& folder, const std::string& poses_file)
    : folder_(folder), poses_file_(poses_file) {
    if (!fs::is_directory(folder)) throw DataError(folder + ": no such folder");
    for (const auto& entry : fs::directory_iterator(folder)) {
        if (!isScanFile(entry.path())) continue;
        // Skipped, it would shift every later scan against its pose.
        if (!entry.is_regular_file()) {
            throw DataError(entry.path().string() +
                            ": not a regular file; expected a .bin, .ply or .pcd scan");
        }
        files_.push_back(entry.path().string());
    }
    std::sort(files_.begin(), files_.end());
    if (files_.empty()) {
        throw DataError(folder +
                        ": no scan files in the folder; expected .bin (KITTI), .ply or "
                        ".pcd files, or a KITTI layout (sequences/NN/velodyne)");
    }
    if (poses_file.empty()) return;
    Trajectory poses = readPoses(poses_file);
    if (poses.size() != files_.size()) {
        throw DataError(poses_file + ": " + std::to_string(poses.size()) + " poses for " +
                        std::to_string(files_.size()) + " scans in " + folder +
                        "; expected one pose per scan");
    }
    if (poses.stamps.empty()) {
        for (std::size_t i = 0; i < poses.size(); ++i) poses.stamps.push_back(kFramePeriod * i);
    }
    ground_truth_ = std::move(poses);
}

Frame FolderSource::read(std::size_t index) const {
    if (index >= size()) {
        throw std::out_of_range(description() + ": no frame " + std::to_string(index));
    }
    Frame frame;
    frame.index = index;
    frame.source = files_[index];
    frame.scan = readScanFile(frame.source);
    frame.scan.stamp = ground_truth_ ? ground_truth_->stamps[index] : kFramePeriod * index;
    if (ground_truth_) frame.ground_truth = ground_truth_->poses[index];
    return frame;
}

std::string FolderSource::description() const {
    std::string d = "folder " + folder_ + " (" + std::to_string(size()) + " frames";
    if (ground_truth_) d += ", ground truth " + poses_file_;
    return d + ")";
}

}  // namespace lidarmesh
