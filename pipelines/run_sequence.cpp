#include "pipelines/run_sequence.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "io/point_cloud_io.hpp"
#include "io/scan_source.hpp"
#include "io/trajectory_io.hpp"
#include "pipelines/odometry_pipeline.hpp"
#include "pipelines/process_memory.hpp"
#include "pipelines/progress.hpp"
#include "pipelines/run_writer.hpp"

namespace lidarmesh {

FrameRange FrameRange::parse(const std::string& text) {
    const auto colon = text.find(':');
    auto number = [&](const std::string& s) -> std::size_t {
        char* end = nullptr;
        const long long v = std::strtoll(s.c_str(), &end, 10);
        if (s.empty() || *end != '\0' || v < 0) {
            throw ConfigError("--frames '" + text +
                              "': expected A:B with non-negative integers, e.g. 0:100 or 50:");
        }
        return static_cast<std::size_t>(v);
    };
    if (colon == std::string::npos) number("");  // throws with the usage
    FrameRange r;
    const std::string a = text.substr(0, colon), b = text.substr(colon + 1);
    if (!a.empty()) r.first = number(a);
    if (!b.empty()) r.end = number(b);
    if (r.end && *r.end <= r.first) {
        throw ConfigError("--frames '" + text + "': the end must be greater than the start");
    }
    return r;
}

namespace {

// --save-local-meshes K: every K-th new mesh target of the map, as PLY, named by the frame
// after which the map offered it.
class LocalMeshSaver {
public:
    LocalMeshSaver(std::string dir, int every) : dir_(std::move(dir)), every_(every) {}
    void update(const RegistrationTarget& target, std::size_t frame) {
        if (every_ <= 0 || !target.mesh || target.version == version_) return;
        version_ = target.version;
        if (seen_++ % static_cast<std::size_t>(every_) != 0) return;
        std::filesystem::create_directories(dir_);
        char name[64];
        std::snprintf(name, sizeof(name), "/local_mesh_%06zu.ply", frame);
        writePly(dir_ + name, *target.mesh);
        ++saved_;
    }
    std::size_t saved() const { return saved_; }

private:
    std::string dir_;
    int every_;
    std::uint64_t version_ = 0;
    std::size_t seen_ = 0, saved_ = 0;
};

}  // namespace

RunSummary runSequence(const RunOptions& options) {
    // Everything that can be checked without data is checked first.
    const PipelineConfig config = PipelineConfig::load(options.config_file);
    OdometryPipeline pipeline(config);

    const auto source =
        openScanSource(options.data, options.sequence, options.poses_file, options.topic);
    const std::size_t end = options.frames.end.value_or(source->size());
    if (options.frames.first >= source->size() || end > source->size()) {
        throw ConfigError("--frames " + std::to_string(options.frames.first) + ":" +
                          std::to_string(end) + " is outside " + source->description() +
                          "; valid: 0:" + std::to_string(source->size()));
    }

    // Ground truth re-expressed relative to the first frame of the range, like the estimate.
    const auto& gt = source->groundTruth();
    if (pipeline.usesGroundTruthPoses() && !gt) {
        throw DataError(options.config_file + ": poses.source is 'ground_truth', but " +
                        source->description() +
                        " has no ground-truth poses (a KITTI poses/NN.txt, or --poses FILE for "
                        "a folder of scans); use poses.source: estimated");
    }
    Trajectory truth;
    if (gt) {
        const SE3 origin_inv = gt->poses[options.frames.first].inverse();
        for (std::size_t i = options.frames.first; i < end; ++i) {
            truth.poses.push_back(origin_inv * gt->poses[i]);
        }
    }

    // timings.csv: reading the frame, then the pipeline's stages (the whole frame's cost).
    std::vector<std::string> stages{"read"};
    for (const auto& stage : OdometryPipeline::stageNames()) stages.push_back(stage);
    RunWriter writer(options.out_dir, stages);
    writer.writeConfig(pipeline.resolvedConfig());
    pipeline.map().setOutputFolder(options.out_dir);
    const auto start = std::chrono::steady_clock::now();
    Progress progress("run", end - options.frames.first);
    RunSummary summary;
    Trajectory estimate;
    LocalMeshSaver local_meshes(writer.path("local_meshes"), options.save_local_meshes);
    for (std::size_t i = options.frames.first; i < end; ++i) {
        FrameTimings timings;
        Frame frame;
        {
            ScopedTimer t(timings, "read");
            frame = source->read(i);
        }
        // poses.source: ground_truth maps at the true pose; the odometry never sees it otherwise.
        const std::optional<SE3> given =
            pipeline.usesGroundTruthPoses()
                ? std::optional<SE3>(truth.poses[i - options.frames.first])
                : std::nullopt;
        const FrameResult result = pipeline.processFrame(frame.scan, given);
        const Map& map = pipeline.map();
        for (const auto& [stage, seconds] : result.timings.stages) timings.add(stage, seconds);
        writer.addFrame(
            i, result.pose, timings,
            {toString(result.status), result.iterations, result.correspondences, result.gate},
            {map.memoryBytes(), map.memoryParts(), map.statistics(), currentRssBytes()});
        local_meshes.update(map.target(), i);
        estimate.poses.push_back(result.pose);
        if (result.status == TrackStatus::Lost) ++summary.lost_frames;
        if (const std::size_t dropped = frame.scan.non_finite_dropped; dropped > 0) {
            // Once, then summed up after the run: a driver's no-return points recur every scan.
            if (summary.scans_with_non_finite == 0) {
                std::fprintf(stderr,
                             "lidarmesh: warning: %s: %zu of %zu points have NaN or Inf "
                             "coordinates, left out (counted per scan in run.json)\n",
                             frame.source.c_str(), dropped, dropped + frame.scan.size());
            }
            ++summary.scans_with_non_finite;
            summary.non_finite_dropped += dropped;
            summary.non_finite_max = std::max(summary.non_finite_max, dropped);
        }
        ++summary.frames;
        if (options.progress) progress.update(summary.frames);
    }
    pipeline.map().finish();
    progress.finish();
    summary.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    pipeline.map().writeMesh(writer.path("mesh.ply"));
    if (const auto cloud = pipeline.map().cloud()) {
        writePointCloudPly(writer.path("map.ply"), cloud->points,
                           cloud->hasNormals() ? &cloud->normals : nullptr);
    }

    nlohmann::json info;
    info["command"] = options.command_line;
    info["config_file"] = options.config_file;
    info["data"] = source->description();
    info["data_path"] = options.data;
    info["sequence"] = options.sequence;
    if (!options.topic.empty()) info["topic"] = options.topic;
    info["frames"] = {options.frames.first, end};
    info["num_frames"] = summary.frames;
    info["wall_time_s"] = summary.wall_seconds;
    info["peak_rss_bytes"] = peakRssBytes();
    {
        // After finish(): what the map holds once the drive is over (e.g. its decimated tiles).
        nlohmann::json after;
        for (const auto& [name, bytes] : pipeline.map().memoryParts())
            after["memory"][name] = bytes;
        for (const auto& [name, value] : pipeline.map().statistics()) {
            after["statistics"][name] = value;
        }
        info["map_after_finish"] = after;
    }
    info["mean_hz"] = summary.wall_seconds > 0 ? summary.frames / summary.wall_seconds : 0.0;
    info["lost_frames"] = summary.lost_frames;
    info["non_finite_points"] = {{"dropped", summary.non_finite_dropped},
                                 {"scans", summary.scans_with_non_finite},
                                 {"max_in_a_scan", summary.non_finite_max}};
    if (summary.scans_with_non_finite > 1) {
        std::fprintf(stderr,
                     "lidarmesh: warning: %zu points with NaN or Inf coordinates left out in %zu "
                     "scans (at most %zu in one)\n",
                     summary.non_finite_dropped, summary.scans_with_non_finite,
                     summary.non_finite_max);
    }
    if (options.save_local_meshes > 0) info["local_meshes_saved"] = local_meshes.saved();
    info["poses_source"] = pipeline.usesGroundTruthPoses() ? "ground_truth" : "estimated";
    if (gt) {
        writeKittiPoses(writer.path("ground_truth.txt"), truth);
        const OdometryErrors e = evaluateOdometry(estimate, truth);
        summary.errors = e;
        info["metrics"] = {
            {"kitti_t_err_percent", e.kitti_t_err}, {"kitti_r_err_deg_per_100m", e.kitti_r_err},
            {"kitti_segments", e.segments},         {"ate_rmse_m", e.ate_rmse},
            {"rpe_t_mean_m", e.rpe_t_mean},         {"rpe_r_mean_deg", e.rpe_r_mean},
            {"rpe_t_max_m", e.rpe_t_max},           {"rpe_r_max_deg", e.rpe_r_max},
            {"path_length_m", e.path_length}};
    }
    writer.finish(info);
    return summary;
}

}  // namespace lidarmesh
