// OdometryPipeline's part of a run checkpoint (pipelines/odometry/run_checkpoint.hpp).

#include "core/checkpoint_archive.hpp"
#include "core/error.hpp"
#include "core/timings.hpp"
#include "pipelines/odometry/odometry_pipeline.hpp"

namespace lidarmesh {

namespace {

void saveMap(CheckpointWriter& out, const Map& map) {
    out.boolean(map.checkpointable());
    if (map.checkpointable()) map.save(out);
}

// Whether the map was loaded (false: it must be replayed).
bool loadMap(CheckpointReader& in, Map& map, const char* which) {
    const bool saved = in.boolean();
    if (saved != map.checkpointable()) {
        in.fail(std::string("the ") + which + (saved ? " was saved" : " was not saved") +
                ", but this map " + (saved ? "cannot load one" : "saves itself"));
    }
    if (saved) map.load(in);
    return saved;
}

}  // namespace

void OdometryPipeline::saveState(CheckpointWriter& out) const {
    if (loop_closer_) {
        // The keyframes, their scans and the pose graph are not in a checkpoint yet.
        throw ConfigError(
            "loop_closure: checkpoints (--checkpoint-every, --resume) are not "
            "supported with loop closure yet; run without them");
    }
    out.section("odometry");
    out.u64(poses_.size());
    for (const SE3& pose : poses_) out.se3(pose);
    out.boolean(gate_.has_value());
    if (gate_) gate_->save(out);
    out.section("odometry.map");
    saveMap(out, *map_);
    out.section("odometry.bootstrap_map");
    saveMap(out, *previous_);
}

void OdometryPipeline::loadState(CheckpointReader& in) {
    in.section("odometry");
    const std::uint64_t n = in.count(12 * sizeof(double));
    poses_.clear();
    poses_.reserve(n);
    for (std::uint64_t i = 0; i < n; ++i) poses_.push_back(in.se3());
    if (in.boolean() != gate_.has_value()) in.fail("registration.gate.adaptive differs");
    if (gate_) gate_->load(in);
    in.section("odometry.map");
    replay_map_ = !loadMap(in, *map_, "map");
    in.section("odometry.bootstrap_map");
    replay_bootstrap_map_ = !loadMap(in, *previous_, "bootstrap map");
}

void OdometryPipeline::replayFrame(std::size_t k, const Scan& input) {
    FrameTimings unused;
    const Prepared p = prepare(input, k, unused);
    const SE3& pose = poses_.at(k);
    if (replay_map_)
        map_->integrate(config_.preprocess.map_points == "source" ? p.source : p.scan, pose);
    if (replay_bootstrap_map_ && !usesGroundTruthPoses()) previous_->integrate(p.scan, pose);
}

}  // namespace lidarmesh
