#include "pipelines/view/run_scans.hpp"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/se3.hpp"
#include "core/trajectory.hpp"
#include "io/scan_source.hpp"
#include "pipelines/view/run_files.hpp"

namespace lidarmesh::view {

namespace fs = std::filesystem;

RunScans::RunScans(fs::path run, std::string data, std::string sequence)
    : data_(std::move(data)), sequence_(std::move(sequence)), run_(std::move(run)) {}
RunScans::~RunScans() = default;

namespace {

// Line `frame` of the run's poses (KITTI 3x4) as a 4x4 matrix.
Eigen::Matrix4d poseOf(const fs::path& run, std::size_t frame) {
    const auto file = runFile(run, "poses.txt");
    if (!file) throw DataError(run.string() + ": no poses.txt");
    std::ifstream in(*file);
    std::string line;
    for (std::size_t i = 0; std::getline(in, line); ++i) {
        if (i != frame) continue;
        std::istringstream words(line);
        Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 4; ++c) {
                if (!(words >> pose(r, c))) throw DataError(file->string() + ": a short line");
            }
        }
        return pose;
    }
    throw DataError(file->string() + ": no pose for frame " + std::to_string(frame));
}

}  // namespace

ScanSource& RunScans::open() {
    if (source_) return *source_;
    std::ifstream in(run_ / "run.json");
    const nlohmann::json info = nlohmann::json::parse(in, nullptr, false);
    std::string data = data_, sequence = sequence_, topic;
    if (in && !info.is_discarded() && info.contains("data_path")) {
        data = info["data_path"].get<std::string>();
        sequence = info.value("sequence", std::string());
        topic = info.value("topic", std::string());
        if (info.contains("frames") && info["frames"].is_array() && !info["frames"].empty()) {
            first_ = info["frames"][0].get<std::size_t>();
        }
    } else if (data.empty()) {
        throw DataError(run_.string() +
                        ": no run.json naming the data yet (a run in progress; `lidarmesh view "
                        "--data DIR --sequence NN` names it)");
    }
    std::error_code ec;
    if (!fs::exists(data, ec)) {
        throw DataError(run_.string() + ": its data '" + data + "' is not there");
    }
    data_ = data;
    source_ = openScanSource(data, sequence, "", topic);
    return *source_;
}

fs::path RunScans::dataFolder() {
    std::lock_guard<std::mutex> lock(mutex_);
    open();
    return data_;
}

std::vector<double> RunScans::groundTruth(std::size_t frames) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& truth = open().groundTruth();
    std::vector<double> xyz;
    if (!truth || truth->size() <= first_) return xyz;
    const SE3 origin_inv = truth->poses[first_].inverse();
    for (std::size_t i = first_; i < truth->size() && i < first_ + frames; ++i) {
        const Eigen::Vector3d t = (origin_inv * truth->poses[i]).translation();
        xyz.insert(xyz.end(), {t.x(), t.y(), t.z()});
    }
    return xyz;
}

std::vector<Eigen::Vector3d> RunScans::scan(std::size_t frame, std::size_t max_points) {
    std::lock_guard<std::mutex> lock(mutex_);
    ScanSource& source = open();
    const Eigen::Matrix4d pose = poseOf(run_, frame);
    if (first_ + frame >= source.size()) {
        throw DataError(run_.string() + ": frame " + std::to_string(frame) + " is past the data");
    }
    const auto points = source.read(first_ + frame).scan.points;
    const std::size_t step = max_points > 0 ? (points.size() + max_points - 1) / max_points : 1;
    std::vector<Eigen::Vector3d> out;
    out.reserve(points.size() / std::max<std::size_t>(step, 1) + 1);
    for (std::size_t i = 0; i < points.size(); i += std::max<std::size_t>(step, 1)) {
        out.push_back(pose.topLeftCorner<3, 3>() * points[i] + pose.topRightCorner<3, 1>());
    }
    return out;
}

}  // namespace lidarmesh::view
