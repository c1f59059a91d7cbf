#include "io/kitti_sequence.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include "core/error.hpp"
#include "io/detail/files.hpp"
#include "io/detail/kitti_layout.hpp"
#include "io/detail/text_rows.hpp"
#include "io/scan_file.hpp"

namespace lidarmesh {

namespace fs = std::filesystem;
namespace kitti = io_detail::kitti;

namespace {

constexpr double kFramePeriod = 0.1;  // the HDL-64E of KITTI spins at 10 Hz

// The absolute, normalised `path` without a trailing separator, so that filename() is the
// folder's name and parent_path() its parent ("seq/00/", "." and "../00" all work).
fs::path absoluteFolder(const fs::path& path) {
    const fs::path p = fs::absolute(path).lexically_normal();
    return p.has_filename() ? p : p.parent_path();
}

std::vector<std::string> sequencesIn(const fs::path& root) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(root / "sequences")) {
        if (fs::is_directory(entry.path() / kitti::kVelodyne)) {
            names.push_back(entry.path().filename().string());
        }
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::string joined(const std::vector<std::string>& names) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    return list.empty() ? "(none)" : list;
}

std::vector<std::string> scanFilesIn(const fs::path& velodyne) {
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(velodyne)) {
        // Only .bin: a "NNNNNN.bin.tmp" left by an interrupted writer is not a scan.
        if (entry.path().extension() != ".bin") continue;
        // Skipped, it would shift every later scan against its pose and stamp.
        if (!entry.is_regular_file()) {
            throw DataError(entry.path().string() +
                            ": not a regular file; expected a KITTI .bin scan");
        }
        files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
        throw DataError(velodyne.string() + ": no .bin scans in the folder");
    }
    return files;
}

// poses/NN.txt of a KITTI root; for a sequence folder ../../poses/NN.txt, then poses.txt.
std::string defaultPosesFile(const fs::path& dir, const std::string& sequence) {
    const fs::path beside_root =
        absoluteFolder(dir).parent_path().parent_path() / "poses" / (sequence + ".txt");
    if (fs::exists(beside_root)) return beside_root.string();
    if (fs::exists(dir / "poses.txt")) return (dir / "poses.txt").string();
    return "";
}

}  // namespace

KittiSequence::KittiSequence(const std::string& root, const std::string& sequence,
                             const std::string& poses_file)
    : root_(root), sequence_(sequence) {
    const fs::path r(root);
    if (fs::is_directory(r / "sequences")) {
        const auto available = sequencesIn(r);
        if (sequence.empty()) {
            throw DataError(root +
                            ": a KITTI root; choose a sequence, available: " + joined(available));
        }
        if (!fs::is_directory(r / "sequences" / sequence / kitti::kVelodyne)) {
            throw DataError(root + ": no sequence '" + sequence + "' (no sequences/" + sequence +
                            "/velodyne); available: " + joined(available));
        }
        dir_ = (r / "sequences" / sequence).string();
    } else if (fs::is_directory(r / kitti::kVelodyne)) {
        dir_ = root;
        if (sequence_.empty()) sequence_ = absoluteFolder(r).filename().string();
    } else {
        throw DataError(root + ": not a KITTI odometry folder; expected " + root +
                        "/sequences/NN/velodyne or " + root + "/velodyne");
    }
    scan_files_ = scanFilesIn(fs::path(dir_) / kitti::kVelodyne);
    loadStamps();
    loadGroundTruth(poses_file.empty() ? defaultPosesFile(dir_, sequence_) : poses_file);
    loadImageSize();
}

void KittiSequence::loadStamps() {
    const fs::path times = fs::path(dir_) / kitti::kTimes;
    if (!fs::exists(times)) {
        for (std::size_t i = 0; i < size(); ++i) stamps_.push_back(kFramePeriod * i);
        return;
    }
    for (const auto& row : io_detail::readNumberRows(times.string())) {
        if (row.values.size() != 1) {
            throw DataError(times.string() + ":" + std::to_string(row.line) +
                            ": expected one stamp per line, got " +
                            std::to_string(row.values.size()) + " numbers");
        }
        stamps_.push_back(row.values[0]);
    }
    if (stamps_.size() != size()) {
        throw DataError(times.string() + ": " + std::to_string(stamps_.size()) + " stamps for " +
                        std::to_string(size()) + " scans in " + dir_ +
                        "/velodyne; expected one per scan");
    }
}

void KittiSequence::loadGroundTruth(const std::string& poses_file) {
    if (poses_file.empty()) return;
    const fs::path calib = fs::path(dir_) / kitti::kCalib;
    if (!fs::exists(calib)) {
        throw DataError(calib.string() + ": not found; it is needed to convert " + poses_file +
                        " from the camera to the LiDAR frame (its 'Tr:' line)");
    }
    Trajectory lidar = cameraToLidar(readKittiPoses(poses_file), readKittiCalibration(calib));
    if (lidar.size() != size()) {
        throw DataError(poses_file + ": " + std::to_string(lidar.size()) + " poses for " +
                        std::to_string(size()) + " scans in " + dir_ +
                        "/velodyne; expected one pose per scan");
    }
    lidar.stamps = stamps_;
    ground_truth_ = std::move(lidar);
    poses_file_ = poses_file;
}

void KittiSequence::loadImageSize() {
    if (const auto image = kitti::readImageSize(dir_)) {
        width_ = image->width;
        height_ = image->height;
    }
}

Frame KittiSequence::read(std::size_t index) const {
    if (index >= size()) {
        throw std::out_of_range(description() + ": no frame " + std::to_string(index));
    }
    Frame frame;
    frame.index = index;
    frame.source = scan_files_[index];
    frame.scan = readKittiBin(frame.source);
    Scan& scan = frame.scan;
    scan.stamp = stamps_[index];
    if (ground_truth_) frame.ground_truth = ground_truth_->poses[index];

    const std::string stem = fs::path(frame.source).stem().string();
    const fs::path times = kitti::sidecar(dir_, kitti::kTimestamps, stem);
    if (fs::exists(times)) {
        const auto values = io_detail::readRawArray<float>(times.string(), 1, kitti::kTimesLayout);
        io_detail::requireOnePerPoint(times.string(), values.size(), scan.size(), frame.source);
        scan.times.assign(values.begin(), values.end());
    }
    const fs::path pixels = kitti::sidecar(dir_, kitti::kPixels, stem);
    if (fs::exists(pixels)) {
        if (width_ == 0) {
            throw DataError(pixels.string() + ": pixel indices without " + dir_ + "/" +
                            kitti::kImageSize + " (\"W H\")");
        }
        const auto values =
            io_detail::readRawArray<std::int32_t>(pixels.string(), 1, kitti::kPixelsLayout);
        io_detail::requireOnePerPoint(pixels.string(), values.size(), scan.size(), frame.source);
        const std::int64_t pixel_count = std::int64_t{width_} * height_;
        const auto bad = std::find_if(values.begin(), values.end(),
                                      [&](std::int32_t p) { return p < 0 || p >= pixel_count; });
        if (bad != values.end()) {
            throw DataError(pixels.string() + ": point " + std::to_string(bad - values.begin()) +
                            " has pixel " + std::to_string(*bad) + ", outside the " +
                            std::to_string(width_) + " x " + std::to_string(height_) + " image");
        }
        scan.pixels.assign(values.begin(), values.end());
        scan.width = width_;
        scan.height = height_;
    }
    return frame;
}

std::string KittiSequence::description() const {
    std::string d =
        "KITTI " + root_ + " sequence " + sequence_ + " (" + std::to_string(size()) + " frames";
    if (ground_truth_) d += ", ground truth " + poses_file_;
    return d + ")";
}

}  // namespace lidarmesh
