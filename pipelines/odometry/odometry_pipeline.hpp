#pragma once
// LiDAR odometry and mapping, per scan as in PUMA (Vizzo et al. 2021, Fig. 2):
// normals -> associate and solve against the map's target -> integrate into the map.
// Every stage is picked by name from YAML; the pipeline only composes them.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "association/association.hpp"
#include "core/point_cloud.hpp"
#include "core/scan.hpp"
#include "core/se3.hpp"
#include "core/timings.hpp"
#include "loop_closure/loop_closer.hpp"
#include "maps/map.hpp"
#include "normals/normal_estimator.hpp"
#include "pipelines/odometry/pipeline_config.hpp"
#include "registration/adaptive_gate.hpp"
#include "registration/gauss_newton.hpp"
#include "registration/kernel.hpp"
#include "registration/metric.hpp"

namespace lidarmesh {

class CheckpointWriter;
class CheckpointReader;

// How a frame's pose was obtained (GroundTruth: given, with poses.source: ground_truth).
enum class TrackStatus { First, Tracked, Bootstrap, Fallback, Lost, GroundTruth };
const char* toString(TrackStatus status);

struct FrameResult {
    SE3 pose;  // sensor to world; the first frame is the world origin
    TrackStatus status = TrackStatus::First;
    std::size_t correspondences = 0;
    int iterations = 0;
    double gate = 0.0;     // the association's outlier gate [m] (0 without registration)
    FrameTimings timings;  // preprocess, normals, registration, map
    // With traceRegistration(true): the iterations of the frame's first registration (against
    // the map's target, or the bootstrap's), before any fallback.
    SolverTrace trace;
};

class OdometryPipeline {
public:
    // Builds every stage and checks that they fit together; a ConfigError otherwise. No data
    // is touched here.
    explicit OdometryPipeline(const PipelineConfig& config);
    // Not moved: the loop closer keeps a callback into this pipeline's map.
    OdometryPipeline(OdometryPipeline&&) = delete;
    OdometryPipeline& operator=(OdometryPipeline&&) = delete;

    // `ground_truth` is the frame's pose (sensor to world, relative to the first frame) when
    // the data has one; with poses.source: ground_truth it replaces registration, and a
    // missing one is a DataError.
    FrameResult processFrame(const Scan& scan, const std::optional<SE3>& ground_truth = {});
    bool usesGroundTruthPoses() const { return config_.poses.groundTruth(); }
    // Whether processFrame fills FrameResult::trace (`lidarmesh run --icp-trace`).
    void traceRegistration(bool on) { trace_ = on; }

    // The configuration with every default filled in, as it ran.
    const YAML::Node& resolvedConfig() const { return resolved_; }
    static const std::vector<std::string>& stageNames();
    Map& map() { return *map_; }
    // The poses processFrame returned; with loop_closure.rebuild_map, each optimisation moves
    // them all into the corrected frame the odometry continues in (poses.txt keeps what was
    // returned).
    const std::vector<SE3>& poses() const { return poses_; }

    // Loop closure (loop_closure section), or null. finishLoopClosure() runs its last
    // optimisation; then loopCloser()->optimizedPoses() holds one pose a frame.
    const LoopCloser* loopCloser() const { return loop_closer_.get(); }
    void finishLoopClosure();
    // Rebuilds of the map at corrected poses (rebuild_map) and their time.
    std::size_t mapRebuilds() const { return map_rebuilds_; }
    double mapRebuildSeconds() const { return map_rebuild_seconds_; }
    // loop_closure.rebuild_mesh: finishLoopClosure() replaced the map by one fused from the
    // keyframes at their optimised poses, and finished it; the keyframes it fused (0: the
    // online map was kept, as when no loop was accepted) and the time, finish() included.
    std::size_t meshRebuildKeyframes() const { return mesh_rebuild_keyframes_; }
    double meshRebuildSeconds() const { return mesh_rebuild_seconds_; }
    // The map's tile folder (Map::setTileFolder), kept for a map rebuilt at the end.
    void setTileFolder(const std::string& folder);

    // Checkpoints (odometry_checkpoint.cpp): everything the next frame depends on - the poses
    // (the constant-velocity model and the bootstrap count are read from them), the adaptive
    // gate, and the map and bootstrap map, each saved whole if it can be.
    void saveState(CheckpointWriter& out) const;
    // Into a pipeline of the same configuration that has processed no frame. A map that was
    // not saved must then be rebuilt: replayFrame(k, scan k) for every saved pose k, in order.
    void loadState(CheckpointReader& in);
    bool needsReplay() const { return replay_map_ || replay_bootstrap_map_; }
    // Integrates scan k (as read) at its saved pose into the maps that were not saved, with
    // the same preprocessing processFrame gave it.
    void replayFrame(std::size_t k, const Scan& input);

private:
    struct Prepared {
        Scan scan;    // cropped, deskewed, with normals: what the bootstrap map integrates
        Scan source;  // what registers (and, with map_points: source, what is mapped)
    };
    // Preprocessing and normals of a scan that comes after `previous` poses.
    Prepared prepare(const Scan& input, std::size_t previous, FrameTimings& timings);
    RegistrationResult registerFrameToFrame(const Scan& source, const SE3& initial,
                                            SolverTrace* trace = nullptr);
    // The scan motion-compensated as preprocess.deskew says, under `motion` per sweep.
    Scan deskewed(const Scan& scan, const SE3& motion, std::size_t previous) const;
    bool lost(const RegistrationResult& r, const SE3& prediction) const;
    // After an optimisation with rebuild_map: the map rebuilt from the keyframes near the
    // sensor at their optimised poses, the bootstrap map from `scan` at its corrected pose, and
    // every pose moved by `correction`.
    void applyLoopCorrection(const SE3& correction, const Scan& scan);
    // rebuild_mesh, after the last optimisation: a fresh map fused from every keyframe at its
    // optimised pose (Map::rebuildSurface) and finished, in place of the online one.
    void rebuildMesh();

    PipelineConfig config_;
    YAML::Node resolved_;
    std::unique_ptr<NormalEstimator> normals_;
    std::unique_ptr<Association> association_;
    std::optional<AdaptiveGate> gate_;  // registration.gate.adaptive
    std::unique_ptr<Association> frame_to_frame_;
    std::unique_ptr<Metric> metric_;
    std::unique_ptr<Kernel> kernel_;
    std::unique_ptr<Map> map_;
    std::vector<SE3> poses_;
    // bootstrap.map: for frame-to-frame (or -map) ICP; left empty with ground-truth poses,
    // where nothing registers (it held 45 MB at the peak of PUMA on the rural drive).
    std::unique_ptr<Map> previous_;
    bool replay_map_ = false, replay_bootstrap_map_ = false;  // loaded without these maps
    bool trace_ = false;
    std::unique_ptr<LoopCloser> loop_closer_;
    std::size_t map_rebuilds_ = 0;
    double map_rebuild_seconds_ = 0.0;
    std::size_t mesh_rebuild_keyframes_ = 0;
    double mesh_rebuild_seconds_ = 0.0;
    std::string tile_folder_;
};

}  // namespace lidarmesh
