#include "pipelines/odometry/odometry_pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include "core/deskew.hpp"
#include "core/error.hpp"
#include "core/scan_filters.hpp"
#include "pipelines/stages/plugins.hpp"

namespace lidarmesh {

const char* toString(TrackStatus status) {
    switch (status) {
        case TrackStatus::First:
            return "first";
        case TrackStatus::Tracked:
            return "tracked";
        case TrackStatus::Bootstrap:
            return "bootstrap";
        case TrackStatus::Fallback:
            return "fallback";
        case TrackStatus::Lost:
            return "lost";
        case TrackStatus::GroundTruth:
            return "ground_truth";
    }
    return "?";
}

namespace {

std::string join(const std::vector<TargetKind>& kinds) {
    std::string s;
    for (const auto k : kinds) s += (s.empty() ? "" : ", ") + toString(k);
    return s;
}

bool overlaps(const std::vector<TargetKind>& a, const std::vector<TargetKind>& b) {
    return std::any_of(a.begin(), a.end(),
                       [&](TargetKind k) { return std::find(b.begin(), b.end(), k) != b.end(); });
}

// Whether pairs found by `association` carry target normals: from the mesh itself, or from
// the point normals the normals stage computes.
bool pairsHaveNormals(const Association& association, const NormalEstimator& normals) {
    if (association.providesNormals()) return true;
    const auto kinds = association.accepts();
    const bool points = std::any_of(kinds.begin(), kinds.end(), [](TargetKind k) {
        return k == TargetKind::Points || k == TargetKind::Voxels;
    });
    return points && normals.producesNormals();
}

std::string typeOf(const YAML::Node& resolved) { return resolved["type"].as<std::string>(); }

}  // namespace

const std::vector<std::string>& OdometryPipeline::stageNames() {
    static const std::vector<std::string> names{"preprocess", "normals", "registration", "map"};
    return names;
}

OdometryPipeline::OdometryPipeline(const PipelineConfig& config) : config_(config) {
    using namespace default_stage;
    for (const auto& plugin : config.plugins) loadPlugin(plugin);
    normals_ = normalsRegistry().create(config.normals, default_stage::normals);
    association_ = associationRegistry().create(config.association, default_stage::association);
    if (config.gate.adaptive) gate_.emplace(config.gate);
    metric_ = metricRegistry().create(config.metric, default_stage::metric);
    kernel_ = kernelRegistry().create(config.kernel, default_stage::kernel);
    frame_to_frame_ =
        associationRegistry().create(config.bootstrap_association, bootstrap_association);
    map_ = mapRegistry().create(config.map, default_stage::map);
    previous_ = mapRegistry().create(config.bootstrap_map, bootstrap_map);

    resolved_ = YAML::Node(YAML::NodeType::Map);
    resolved_["preprocess"] = config.preprocess.toYaml();
    resolved_["normals"] = normalsRegistry().resolve(config.normals, default_stage::normals);
    YAML::Node reg(YAML::NodeType::Map);
    reg["association"] =
        associationRegistry().resolve(config.association, default_stage::association);
    reg["metric"] = metricRegistry().resolve(config.metric, default_stage::metric);
    reg["kernel"] = kernelRegistry().resolve(config.kernel, default_stage::kernel);
    reg["solver"] = config.solver.toYaml();
    reg["gate"] = config.gate.toYaml();
    resolved_["registration"] = reg;
    YAML::Node boot(YAML::NodeType::Map);
    boot["scans"] = config.bootstrap_scans;
    boot["association"] =
        associationRegistry().resolve(config.bootstrap_association, bootstrap_association);
    boot["map"] = mapRegistry().resolve(config.bootstrap_map, bootstrap_map);
    resolved_["bootstrap"] = boot;
    resolved_["tracking"] = config.tracking.toYaml();
    resolved_["map"] = mapRegistry().resolve(config.map, default_stage::map);
    resolved_["poses"] = config.poses.toYaml();
    // Only when there are any, so that configurations without plugins resolve as before.
    for (const auto& plugin : config.plugins) resolved_["plugins"].push_back(plugin);
    // Likewise: a configuration without loop_closure resolves (and runs) as before.
    if (config.loop_closure) {
        loop_closer_ = std::make_unique<LoopCloser>(*config.loop_closure);
        resolved_["loop_closure"] = loop_closer_->resolved();
    }

    // Do the stages fit together? Each failure names both sides and what would fit.
    const std::string assoc = typeOf(reg["association"]);
    const std::string metric = typeOf(reg["metric"]);
    const std::string map = typeOf(resolved_["map"]);
    const std::string normals = typeOf(resolved_["normals"]);
    if (!overlaps(map_->provides(), association_->accepts())) {
        config.association["type"].fail(
            "association '" + assoc + "' searches " + join(association_->accepts()) +
            " targets, but map '" + map + "' provides " + join(map_->provides()) +
            "; choose an association that accepts " + join(map_->provides()));
    }
    if (metric_->needsTargetNormals() && !pairsHaveNormals(*association_, *normals_)) {
        config.metric["type"].fail(
            "metric '" + metric + "' needs target normals, but association '" + assoc +
            "' gets them only from point normals and normals.type is '" + normals +
            "'; use normals range_image or pca, or metric point_to_point");
    }
    if (association_->pairsAlongRays() && !metric_->needsTargetNormals()) {
        // Measured: from 0.1 m and 1 deg off, ray casting with point-to-point drifts metres
        // away (tests/unit/registration/association_matrix_test.cpp).
        config.metric["type"].fail("metric '" + metric + "' cannot use association '" + assoc +
                                   "': each target lies on the point's own ray, so the "
                                   "point-to-point residual measures range only and the pose "
                                   "drifts along the surfaces; use point_to_plane or "
                                   "plane_to_plane, or association nearest_neighbor");
    }
    if (metric_->needsSourceNormals() && !normals_->producesNormals()) {
        config.metric["type"].fail("metric '" + metric +
                                   "' needs source normals, but normals.type is '" + normals +
                                   "'; use normals range_image or pca");
    }
    const auto boot_provides = previous_->provides();
    const auto points_kinds = std::vector<TargetKind>{TargetKind::Points, TargetKind::Voxels};
    if (!overlaps(boot_provides, points_kinds)) {
        config.bootstrap_map["type"].fail(
            "the bootstrap registers with point_map association, but map '" + typeOf(boot["map"]) +
            "' provides " + join(boot_provides) + "; use last_scan or points");
    }
    const auto f2f = frame_to_frame_->accepts();
    if (!overlaps(f2f, boot_provides)) {
        config.bootstrap_association["type"].fail(
            "the frame-to-frame association registers against the bootstrap map '" +
            typeOf(boot["map"]) + "', which provides " + join(boot_provides) + ", but '" +
            typeOf(boot["association"]) + "' searches " + join(f2f) +
            "; use point_map (or voxel_hash with bootstrap.map points)");
    }
    if (metric_->needsTargetNormals() && !pairsHaveNormals(*frame_to_frame_, *normals_)) {
        config.metric["type"].fail(
            "metric '" + metric +
            "' needs target normals for frame-to-frame ICP, but normals.type is '" + normals +
            "'; use normals range_image or pca");
    }
    if (loop_closer_ && config.poses.groundTruth()) {
        config.loop_closure->node.fail(
            "loop_closure needs poses.source: estimated (with ground-truth poses there is no "
            "drift to correct); remove loop_closure or use poses.source: estimated");
    }
    if (loop_closer_ && config.loop_closure->rebuild_map &&
        !overlaps(map_->provides(), points_kinds)) {
        config.loop_closure->node["rebuild_map"].fail(
            "true, but map '" + map + "' is a surface (" + join(map_->provides()) +
            "), not points that a rebuild from the keyframes "
            "reproduces; set rebuild_map: false (only the pose graph is corrected) or use "
            "map: points");
    }
    if (loop_closer_ && config.loop_closure->rebuild_mesh) {
        if (!map_->rebuildsSurface()) {
            config.loop_closure->node["rebuild_mesh"].fail(
                "true, but map '" + map +
                "' cannot re-fuse its surface from keyframes; set rebuild_mesh: false or use "
                "map: tsdf_blocks");
        }
        // A keyframe keeps only what the map would integrate of its scan.
        loop_closer_->keepScansAs([this](const Scan& s) { return map_->keyframeScan(s); });
    }
}

bool OdometryPipeline::lost(const RegistrationResult& r, const SE3& prediction) const {
    if (r.correspondences < static_cast<std::size_t>(config_.tracking.min_correspondences)) {
        return true;
    }
    // The second frame has no velocity to predict with, so its jump says nothing.
    return poses_.size() >= 2 &&
           (r.pose.translation() - prediction.translation()).norm() > config_.tracking.max_jump;
}

RegistrationResult OdometryPipeline::registerFrameToFrame(const Scan& source, const SE3& initial,
                                                          SolverTrace* trace) {
    frame_to_frame_->setTarget(previous_->target());
    return registerScan(source.points, source.normals, source.origin, initial,
                        {*frame_to_frame_, *metric_, *kernel_}, config_.solver, trace);
}

Scan OdometryPipeline::deskewed(const Scan& scan, const SE3& motion, std::size_t previous) const {
    const PreprocessConfig& c = config_.preprocess;
    if (c.deskew == "none" || previous < 2) return scan;
    const bool times = c.deskew == "times";
    if (times && !scan.hasTimes()) {
        throw DataError("frame " + std::to_string(previous) +
                        ": preprocess.deskew is 'times' but the scan has no per-point times; "
                        "use 'azimuth' (times from the point directions)");
    }
    const std::vector<double> fractions =
        times ? sweepFractionsFromTimes(scan, c.sweep_period) : sweepFractionsFromAzimuth(scan);
    return deskew(scan, fractions, motion, c.deskew_reference);
}

OdometryPipeline::Prepared OdometryPipeline::prepare(const Scan& input, std::size_t previous,
                                                     FrameTimings& timings) {
    Prepared out;
    std::optional<Scan> vertex_map;  // what registration uses instead of `scan`, if anything
    const SE3 motion =
        previous > 1 ? poses_[previous - 2].inverse() * poses_[previous - 1] : SE3::identity();
    {
        ScopedTimer t(timings, "preprocess");
        out.scan = cropRange(input, config_.preprocess.min_range, config_.preprocess.max_range);
        out.scan = deskewed(out.scan, motion, previous);
    }
    {
        ScopedTimer t(timings, "normals");
        vertex_map = normals_->computeWithSource(out.scan);
    }
    {
        ScopedTimer t(timings, "preprocess");
        out.source = voxelDownsample(vertex_map ? *vertex_map : out.scan, config_.preprocess.voxel);
    }
    return out;
}

FrameResult OdometryPipeline::processFrame(const Scan& input,
                                           const std::optional<SE3>& ground_truth) {
    FrameResult out;
    // Constant-velocity model: the last motion, repeated (identity until two poses exist).
    const SE3 motion =
        poses_.size() > 1 ? poses_[poses_.size() - 2].inverse() * poses_.back() : SE3::identity();
    const Prepared prepared = prepare(input, poses_.size(), out.timings);
    const Scan& scan = prepared.scan;
    const Scan& source = prepared.source;
    {
        ScopedTimer t(out.timings, "registration");
        if (config_.poses.groundTruth()) {
            // Mapping only (PUMA Table I with ground-truth poses): no registration at all.
            if (!ground_truth) {
                throw DataError("frame " + std::to_string(poses_.size()) +
                                ": poses.source is 'ground_truth' but the frame has no "
                                "ground-truth pose; use poses.source: estimated");
            }
            out.pose = *ground_truth;
            out.status = TrackStatus::GroundTruth;
        } else if (poses_.empty()) {
            out.pose = SE3::identity();
            out.status = TrackStatus::First;
        } else {
            const SE3 prediction = poses_.back() * motion;
            const RegistrationTarget target = map_->target();
            const std::vector<TargetKind> kinds = association_->accepts();
            const bool bootstrap =
                poses_.size() < static_cast<std::size_t>(config_.bootstrap_scans) ||
                std::none_of(kinds.begin(), kinds.end(),
                             [&](TargetKind k) { return target.has(k); });
            RegistrationResult r;
            SolverTrace* trace = trace_ ? &out.trace : nullptr;
            if (bootstrap) {
                r = registerFrameToFrame(source, prediction, trace);
                out.status = TrackStatus::Bootstrap;
            } else {
                association_->setTarget(target);
                if (gate_) association_->setMaxDistance(gate_->gate());
                out.gate = association_->maxDistance();
                r = registerScan(source.points, source.normals, source.origin, prediction,
                                 {*association_, *metric_, *kernel_}, config_.solver, trace);
                out.status = TrackStatus::Tracked;
                if (lost(r, prediction)) {
                    r = registerFrameToFrame(source, prediction);
                    out.status = TrackStatus::Fallback;
                } else if (gate_) {
                    gate_->update(prediction.inverse() * r.pose);
                }
            }
            if (lost(r, prediction)) {
                // Nothing to trust: keep moving as before rather than jump.
                r.pose = prediction;
                out.status = TrackStatus::Lost;
            }
            out.pose = r.pose;
            out.correspondences = r.correspondences;
            out.iterations = r.iterations;
        }
    }
    {
        ScopedTimer t(out.timings, "map");
        // The association's index of a target the map is about to replace (the ray caster's
        // BVH of the last local mesh) would only sit beside the map's work on the next one.
        if (map_->replacesTargetOnIntegrate()) association_->setTarget(RegistrationTarget{});
        map_->integrate(config_.preprocess.map_points == "source" ? source : scan, out.pose);
        if (!usesGroundTruthPoses()) previous_->integrate(scan, out.pose);
    }
    poses_.push_back(out.pose);
    if (loop_closer_) {
        ScopedTimer t(out.timings, "loop_closure");
        const Scan& mapped = config_.preprocess.map_points == "source" ? source : scan;
        const LoopCloser::Update update =
            loop_closer_->addFrame(poses_.size() - 1, out.pose, mapped);
        if (update.correct) applyLoopCorrection(update.correction, scan);
    }
    return out;
}

void OdometryPipeline::applyLoopCorrection(const SE3& correction, const Scan& scan) {
    const auto t0 = std::chrono::steady_clock::now();
    // Let go of the old targets first: a new map at the old one's address must not be taken
    // for it by an association's cache.
    association_->setTarget(RegistrationTarget{});
    frame_to_frame_->setTarget(RegistrationTarget{});
    map_.reset();
    map_ = mapRegistry().create(config_.map, default_stage::map);
    const auto& keyframes = loop_closer_->keyframes();
    for (const std::size_t k : loop_closer_->keyframesNear(keyframes.size() - 1)) {
        map_->integrate(loop_closer_->keyframeScan(k), keyframes[k].pose);
    }
    for (SE3& pose : poses_) pose = correction * pose;
    previous_ = mapRegistry().create(config_.bootstrap_map, default_stage::bootstrap_map);
    previous_->integrate(scan, poses_.back());
    ++map_rebuilds_;
    map_rebuild_seconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void OdometryPipeline::finishLoopClosure() {
    if (!loop_closer_) return;
    loop_closer_->finish();
    // Without an optimisation the keyframes are where the online map put them.
    if (loop_closer_->config().rebuild_mesh && loop_closer_->times().optimizations > 0) {
        rebuildMesh();
    }
}

void OdometryPipeline::rebuildMesh() {
    const auto t0 = std::chrono::steady_clock::now();
    association_->setTarget(RegistrationTarget{});
    frame_to_frame_->setTarget(RegistrationTarget{});
    map_.reset();  // first: the online map's TSDF and tiles need not sit beside the new ones
    map_ = mapRegistry().create(config_.map, default_stage::map);
    if (!tile_folder_.empty()) map_->setTileFolder(tile_folder_);
    const auto& keyframes = loop_closer_->keyframes();
    std::vector<SE3> poses;
    poses.reserve(keyframes.size());
    for (const Keyframe& kf : keyframes) poses.push_back(kf.pose);
    map_->rebuildSurface(poses, [&](std::size_t k) { return loop_closer_->keyframeScan(k); });
    map_->finish();
    mesh_rebuild_keyframes_ = keyframes.size();
    mesh_rebuild_seconds_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void OdometryPipeline::setTileFolder(const std::string& folder) {
    tile_folder_ = folder;
    map_->setTileFolder(folder);
}

}  // namespace lidarmesh
