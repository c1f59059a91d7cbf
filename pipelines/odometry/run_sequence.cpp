#include "pipelines/odometry/run_sequence.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/mesh_io.hpp"
#include "io/point_cloud_io.hpp"
#include "io/scan_source.hpp"
#include "io/trajectory_io.hpp"
#include "loop_closure/loop_evaluation.hpp"
#include "pipelines/odometry/icp_trace_file.hpp"
#include "pipelines/odometry/odometry_pipeline.hpp"
#include "pipelines/odometry/process_memory.hpp"
#include "pipelines/odometry/progress.hpp"
#include "pipelines/odometry/run_checkpoint.hpp"
#include "pipelines/odometry/run_writer.hpp"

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
    void save(CheckpointWriter& out) const {
        out.u64(version_);
        out.u64(seen_);
        out.u64(saved_);
    }
    void load(CheckpointReader& in) {
        version_ = in.u64();
        seen_ = in.u64();
        saved_ = in.u64();
    }

private:
    std::string dir_;
    int every_;
    std::uint64_t version_ = 0;
    std::size_t seen_ = 0, saved_ = 0;
};

nlohmann::json odometryErrorsJson(const OdometryErrors& e) {
    return {{"kitti_t_err_percent", e.kitti_t_err}, {"kitti_r_err_deg_per_100m", e.kitti_r_err},
            {"kitti_segments", e.segments},         {"ate_rmse_m", e.ate_rmse},
            {"rpe_t_mean_m", e.rpe_t_mean},         {"rpe_r_mean_deg", e.rpe_r_mean},
            {"rpe_t_max_m", e.rpe_t_max},           {"rpe_r_max_deg", e.rpe_r_max},
            {"path_length_m", e.path_length}};
}

// run.json's loop_closure: what was found and accepted, and what it cost.
nlohmann::json loopClosureJson(const LoopCloser& closer, const OdometryPipeline& pipeline,
                               double wall_seconds) {
    const LoopClosureTimes& t = closer.times();
    const double total = t.search_s + t.verification_s + t.optimization_s;
    // Every correction of the map: point-map rebuilds, the keyframe scans kept for them, and
    // the surface re-fused at the end.
    const double corrections =
        pipeline.mapRebuildSeconds() + t.keep_s + pipeline.meshRebuildSeconds();
    nlohmann::json out = {{"keyframes", closer.keyframes().size()},
            {"loops_found", closer.loops().size()},
            {"loops_accepted", closer.acceptedLoops()},
            {"optimizations", t.optimizations},
            {"search_s", t.search_s},
            {"verification_s", t.verification_s},
            {"optimization_s", t.optimization_s},
            {"map_rebuilds", pipeline.mapRebuilds()},
            {"map_rebuild_s", pipeline.mapRebuildSeconds()},
            {"share_of_run", wall_seconds > 0 ? total / wall_seconds : 0.0},
            {"share_of_run_with_rebuilds",
             wall_seconds > 0 ? (total + corrections) / wall_seconds : 0.0}};
    if (closer.config().rebuild_map || closer.config().rebuild_mesh) {
        out["keyframe_scans_s"] = t.keep_s;
        std::size_t points = 0;
        for (const Keyframe& kf : closer.keyframes()) points += kf.points.size();
        out["keyframe_scan_points"] = points;
    }
    if (closer.config().rebuild_mesh) {
        out["mesh_rebuild_keyframes"] = pipeline.meshRebuildKeyframes();
        out["mesh_rebuild_s"] = pipeline.meshRebuildSeconds();
    }
    return out;
}

// loops.csv: every loop the detector proposed and what the verifier said of it.
void writeLoopsCsv(const std::string& path, const LoopCloser& closer) {
    AtomicFile file(path);
    std::ostream& out = file.stream();
    out << "query_frame,candidate_frame,query_keyframe,candidate_keyframe,score,yaw_deg,"
           "inlier_ratio,rmse_m,offset_m,iterations,accepted,reason,optimized\n";
    char line[512];
    for (const LoopRecord& l : closer.loops()) {
        const LoopVerification& v = l.verification;
        std::snprintf(line, sizeof(line), "%zu,%zu,%zu,%zu,%.6f,%.3f,%.6f,%.6f,%.6f,%d,%d,%s,%d\n",
                      l.query_frame, l.candidate_frame, l.query_keyframe, l.candidate_keyframe,
                      l.score, l.yaw * 180.0 / M_PI, v.inlier_ratio, v.rmse, v.offset, v.iterations,
                      v.accepted ? 1 : 0, v.reason.c_str(), l.optimized ? 1 : 0);
        out << line;
    }
    file.commit();
}

}  // namespace

RunSummary runSequence(const RunOptions& options) {
    // Everything that can be checked without data is checked first.
    const PipelineConfig config = PipelineConfig::load(options.config_file);
    OdometryPipeline pipeline(config);
    if (pipeline.loopCloser() && (options.checkpoint_every > 0 || options.resume)) {
        // The keyframes, their scans and the pose graph are not in a checkpoint yet.
        throw ConfigError(options.config_file +
                          ": loop_closure cannot be combined with --checkpoint-every or "
                          "--resume yet; run without them");
    }
    if (options.icp_trace && options.resume) {
        // The trace is a diagnosis of whole runs: a resumed run would trace only its tail.
        throw ConfigError("--icp-trace cannot be combined with --resume; run without --resume");
    }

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

    // What a checkpoint must share with this run for --resume.
    YAML::Emitter resolved_text;
    resolved_text << pipeline.resolvedConfig();
    const std::vector<ResumeKey> resume_keys{
        {"the resolved configuration", resolved_text.c_str()},
        {"the git revision", gitRevision() + (gitDirty() ? " (with uncommitted changes)" : "")},
        {"the data", source->description() + ", " + std::to_string(source->size()) + " frames"},
        {"the ground-truth poses file (--poses)", options.poses_file},
        {"the frame range (--frames)",
         std::to_string(options.frames.first) + ":" + std::to_string(end)},
        {"--save-local-meshes", std::to_string(options.save_local_meshes)}};
    if (options.resume && !std::filesystem::exists(checkpointFile(options.out_dir))) {
        const bool complete = std::filesystem::exists(options.out_dir + "/run.json");
        throw ConfigError(
            options.out_dir + ": --resume: no checkpoint to resume from (" +
            checkpointFile(options.out_dir) + ")" +
            (complete ? "; the run there is complete (run.json)"
                      : "; a run writes one every --checkpoint-every K frames; run without "
                        "--resume to start over"));
    }

    // The checkpoint is checked before anything in the folder is touched.
    std::optional<CheckpointReader> checkpoint;
    if (options.resume) {
        checkpoint.emplace(readCheckpoint(options.out_dir));
        checkpoint->section("run");
        checkResumeKeys(*checkpoint, resume_keys);
    }

    // timings.csv: reading the frame, then the pipeline's stages (the whole frame's cost).
    std::vector<std::string> stages{"read"};
    for (const auto& stage : OdometryPipeline::stageNames()) stages.push_back(stage);
    if (pipeline.loopCloser()) stages.push_back("loop_closure");
    RunWriter writer(options.out_dir, stages);
    writer.writeConfig(pipeline.resolvedConfig());
    pipeline.setTileFolder(writer.stagedFolder("mesh_tiles", options.resume));
    const auto start = std::chrono::steady_clock::now();
    Progress progress("run", end - options.frames.first);
    RunSummary summary;
    Trajectory estimate;
    LocalMeshSaver local_meshes(writer.stagedFolder("local_meshes", options.resume),
                                options.save_local_meshes);
    // --live-mesh K: the mesh so far, replaced atomically (writePly), for a viewer to follow.
    const std::string live_mesh_file =
        (std::filesystem::path(options.out_dir) / "live_mesh.ply").string();
    std::optional<IcpTraceFile> icp_trace;
    if (options.icp_trace) {
        icp_trace.emplace(writer.staged("icp_trace.csv"));
        pipeline.traceRegistration(true);
    }

    // Checkpoints: what the run has done so far, written every checkpoint_every frames.
    std::size_t next = options.frames.first;
    double earlier_seconds = 0.0;  // wall time of the runs before this resume
    std::vector<std::size_t> resumed_at;
    double resume_seconds = 0.0, checkpoint_seconds = 0.0;
    std::size_t checkpoints = 0, checkpoint_bytes = 0;
    auto saveCheckpoint = [&](std::size_t next_frame) {
        const auto t0 = std::chrono::steady_clock::now();
        CheckpointWriter out;
        out.section("run");
        saveResumeKeys(out, resume_keys);
        out.u64(next_frame);
        for (const std::size_t v : {summary.frames, summary.lost_frames, summary.non_finite_dropped,
                                    summary.scans_with_non_finite, summary.non_finite_max}) {
            out.u64(v);
        }
        out.f64(earlier_seconds +
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        out.podVector(resumed_at);
        local_meshes.save(out);
        writer.save(out);
        pipeline.saveState(out);
        writeCheckpoint(options.out_dir, out);
        checkpoint_bytes = out.size();
        ++checkpoints;
        checkpoint_seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    if (checkpoint) {
        CheckpointReader& in = *checkpoint;
        next = in.u64();
        if (next <= options.frames.first || next >= end) in.fail("a next frame outside the range");
        for (std::size_t* v : {&summary.frames, &summary.lost_frames, &summary.non_finite_dropped,
                               &summary.scans_with_non_finite, &summary.non_finite_max}) {
            *v = in.u64();
        }
        earlier_seconds = in.f64();
        resumed_at = in.podVector<std::size_t>();
        local_meshes.load(in);
        writer.restore(in);
        pipeline.loadState(in);
        if (!in.atEnd()) in.fail("bytes after the last section");
        if (pipeline.poses().size() != next - options.frames.first ||
            summary.frames != next - options.frames.first) {
            in.fail("poses for another number of frames than the next frame says");
        }
        if (pipeline.needsReplay()) {
            // Maps that cannot save themselves: the same scans again, at their saved poses.
            for (std::size_t i = options.frames.first; i < next; ++i) {
                pipeline.replayFrame(i - options.frames.first, source->read(i).scan);
            }
        }
        estimate.poses = pipeline.poses();
        resumed_at.push_back(next);
        resume_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (options.progress) progress.update(summary.frames);
    } else {
        // A checkpoint of an earlier run in this folder must not be resumed into this one.
        std::filesystem::remove_all(checkpointDir(options.out_dir));
    }
    for (std::size_t i = next; i < end; ++i) {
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
        if (icp_trace) icp_trace->add(i, toString(result.status), result.trace);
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
        if (options.live_mesh > 0 &&
            summary.frames % static_cast<std::size_t>(options.live_mesh) == 0) {
            pipeline.map().writeMesh(live_mesh_file);
        }
        if (options.progress) progress.update(summary.frames);
        if (options.checkpoint_every > 0 && i + 1 < end &&
            summary.frames % static_cast<std::size_t>(options.checkpoint_every) == 0) {
            saveCheckpoint(i + 1);
        }
    }
    const auto finish_start = std::chrono::steady_clock::now();
    pipeline.finishLoopClosure();
    pipeline.map().finish();
    const double finish_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - finish_start).count();
    progress.finish();
    summary.wall_seconds =
        earlier_seconds +
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    pipeline.map().writeMesh(writer.staged("mesh.ply"));
    std::filesystem::remove(live_mesh_file);
    if (const auto cloud = pipeline.map().cloud()) {
        writePointCloudPly(writer.staged("map.ply"), cloud->points,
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
    info["finish_s"] = finish_seconds;  // the map's work once the last frame is in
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
        writeKittiPoses(writer.staged("ground_truth.txt"), truth);
        const OdometryErrors e = evaluateOdometry(estimate, truth);
        summary.errors = e;
        info["metrics"] = odometryErrorsJson(e);
    }
    if (const LoopCloser* closer = pipeline.loopCloser()) {
        info["loop_closure"] = loopClosureJson(*closer, pipeline, summary.wall_seconds);
        summary.loop_closure = true;
        summary.loops_found = closer->loops().size();
        summary.loops_accepted = closer->acceptedLoops();
        Trajectory optimized;
        optimized.poses = closer->optimizedPoses();
        writeKittiPoses(writer.staged("poses_optimized.txt"), optimized);
        writeLoopsCsv(writer.staged("loops.csv"), *closer);
        if (gt) {
            const OdometryErrors e = evaluateOdometry(optimized, truth);
            info["metrics_optimized"] = odometryErrorsJson(e);
            summary.errors_optimized = e;
            const LoopEvaluation loops = evaluateLoops(*closer, truth.poses);
            info["loop_closure"]["ground_truth"] = {
                {"revisit_radius_m", 5.0},
                {"min_separation_m", 100.0},
                {"keyframes_with_revisit", loops.keyframes_with_revisit},
                {"keyframes_closed", loops.keyframes_closed},
                {"accepted", loops.accepted},
                {"accepted_true", loops.accepted_true},
                {"precision", loops.precision},
                {"recall", loops.recall},
                {"max_translation_error_m", loops.max_translation_error},
                {"max_rotation_error_deg", loops.max_rotation_error_deg}};
        }
        info["metrics_of"] = {{"metrics", "poses.txt (online)"},
                              {"metrics_optimized", "poses_optimized.txt (pose graph)"}};
    }
    if (options.checkpoint_every > 0 || options.resume) {
        // Timing and size only: no result depends on them.
        info["checkpoint"] = {{"every", options.checkpoint_every}, {"written", checkpoints},
                              {"last_bytes", checkpoint_bytes},    {"write_s", checkpoint_seconds},
                              {"resumed_at_frames", resumed_at},   {"resume_s", resume_seconds}};
    }
    writer.finish(info);
    std::filesystem::remove_all(checkpointDir(options.out_dir));
    return summary;
}

}  // namespace lidarmesh
