#include "loop_closure/loop_closer.hpp"

#include <chrono>

#include "core/scan_filters.hpp"

namespace lidarmesh {

namespace {
double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

LoopCloser::LoopCloser(const LoopClosureConfig& config) : config_(config) {
    using namespace default_stage;
    detector_ = loopDetectorRegistry().create(config.detector, loop_detector);
    verifier_ = loopVerifierRegistry().create(config.verifier, loop_verifier);
    optimizer_ = poseGraphOptimizerRegistry().create(config.optimizer, loop_optimizer);
    resolved_ = config.toYaml();
    resolved_["detector"] = loopDetectorRegistry().resolve(config.detector, loop_detector);
    resolved_["verifier"] = loopVerifierRegistry().resolve(config.verifier, loop_verifier);
    resolved_["optimizer"] = poseGraphOptimizerRegistry().resolve(config.optimizer, loop_optimizer);
}

YAML::Node LoopCloser::resolved() const { return resolved_; }

std::size_t LoopCloser::acceptedLoops() const {
    std::size_t n = 0;
    for (const auto& l : loops_) n += l.verification.accepted ? 1 : 0;
    return n;
}

void LoopCloser::addKeyframe(std::size_t frame, const SE3& pose, const Scan& mapped) {
    Keyframe kf;
    kf.id = keyframes_.size();
    kf.frame = frame;
    kf.travelled = travelled_;
    if (keyframes_.empty()) {
        kf.pose = pose;
    } else {
        // The odometry from the last keyframe, chained onto its current estimate.
        const SE3 odometry = anchors_.back().inverse() * pose;
        kf.pose = keyframes_.back().pose * odometry;
        graph_.edges.push_back({kf.id - 1, kf.id, odometry, false});
    }
    if (config_.rebuild_map || config_.rebuild_mesh) {  // kept only to rebuild the map from
        const auto t0 = std::chrono::steady_clock::now();
        Scan reduced;
        if (keep_) reduced = keep_(mapped);
        const Scan& kept = keep_ ? reduced : mapped;
        kf.points.reserve(kept.size());
        for (const auto& p : kept.points) kf.points.push_back(p.cast<float>());
        if (kept.hasNormals()) {
            kf.normals.reserve(kept.size());
            for (const auto& n : kept.normals) kf.normals.push_back(n.cast<float>());
        }
        times_.keep_s += secondsSince(t0);
    }
    kf.origin = mapped.origin;
    const Scan coarse = voxelDownsample(mapped, verifier_->voxel());
    kf.coarse_points = coarse.points;
    kf.coarse_normals = coarse.hasNormals()
                            ? coarse.normals
                            : std::vector<Eigen::Vector3d>(coarse.size(), Eigen::Vector3d::Zero());
    // The descriptor in a levelled frame at the sensor (roll and pitch taken out).
    const Eigen::Matrix3d tilt = tiltOf(kf.pose.rotation());
    std::vector<Eigen::Vector3d> level(mapped.size());
    for (std::size_t i = 0; i < mapped.size(); ++i) {
        level[i] = tilt * (mapped.points[i] - mapped.origin);
    }
    detector_->describe(kf, level);
    keyframes_.push_back(std::move(kf));
    anchors_.push_back(pose);
    graph_.nodes.push_back(keyframes_.back().pose);
}

LoopCloser::Update LoopCloser::addFrame(std::size_t frame, const SE3& pose, const Scan& mapped) {
    Update update;
    if (!frames_.empty()) {
        const double step = (last_pose_.inverse() * pose).translation().norm();
        travelled_ += step;
        since_keyframe_ += step;
    }
    last_pose_ = pose;
    if (!keyframes_.empty() && since_keyframe_ < config_.keyframe_distance) {
        frames_.push_back({keyframes_.size() - 1, anchors_.back().inverse() * pose});
        return update;
    }
    since_keyframe_ = 0.0;
    auto t0 = std::chrono::steady_clock::now();
    addKeyframe(frame, pose, mapped);
    frames_.push_back({keyframes_.size() - 1, SE3::identity()});
    const std::optional<LoopCandidate> candidate = detector_->query(keyframes_);
    times_.search_s += secondsSince(t0);
    if (!candidate) return update;

    t0 = std::chrono::steady_clock::now();
    LoopRecord record;
    record.query_keyframe = candidate->query;
    record.candidate_keyframe = candidate->candidate;
    record.query_frame = keyframes_[candidate->query].frame;
    record.candidate_frame = keyframes_[candidate->candidate].frame;
    record.score = candidate->score;
    record.yaw = candidate->yaw;
    record.verification = verifier_->verify(keyframes_, *candidate);
    times_.verification_s += secondsSince(t0);
    if (record.verification.accepted) {
        graph_.edges.push_back(
            {candidate->candidate, candidate->query, record.verification.relative, true});
        pending_ = true;
        if (record.verification.offset > config_.optimize_above) {
            record.optimized = true;
            optimize();
            update.optimized = true;
            if (config_.rebuild_map) {
                // The caller's frame moves with this keyframe: from now on its odometry
                // continues from the keyframe's optimised pose.
                update.correct = true;
                update.correction = keyframes_.back().pose * anchors_.back().inverse();
                anchors_.back() = keyframes_.back().pose;
                last_pose_ = update.correction * last_pose_;
            }
        }
    }
    loops_.push_back(std::move(record));
    return update;
}

void LoopCloser::optimize() {
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < keyframes_.size(); ++k) graph_.nodes[k] = keyframes_[k].pose;
    optimizer_->optimize(graph_);
    for (std::size_t k = 0; k < keyframes_.size(); ++k) keyframes_[k].pose = graph_.nodes[k];
    pending_ = false;
    ++times_.optimizations;
    times_.optimization_s += secondsSince(t0);
}

void LoopCloser::finish() {
    if (pending_) optimize();
}

std::vector<SE3> LoopCloser::optimizedPoses() const {
    std::vector<SE3> out;
    out.reserve(frames_.size());
    for (const FrameLink& f : frames_) out.push_back(keyframes_[f.keyframe].pose * f.relative);
    return out;
}

Scan LoopCloser::keyframeScan(std::size_t k) const {
    const Keyframe& kf = keyframes_[k];
    Scan scan;
    scan.points.reserve(kf.points.size());
    for (const auto& p : kf.points) scan.points.push_back(p.cast<double>());
    scan.normals.reserve(kf.normals.size());
    for (const auto& n : kf.normals) scan.normals.push_back(n.cast<double>());
    scan.origin = kf.origin;
    return scan;
}

std::vector<std::size_t> LoopCloser::keyframesNear(std::size_t centre) const {
    std::vector<std::size_t> out;
    const Eigen::Vector3d c = keyframes_[centre].pose.translation();
    for (const Keyframe& kf : keyframes_) {
        if ((kf.pose.translation() - c).norm() <= config_.rebuild_radius) out.push_back(kf.id);
    }
    return out;
}

}  // namespace lidarmesh
