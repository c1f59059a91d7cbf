#pragma once
// Loop closure over a run, frame by frame: keyframes every `keyframe_distance` metres, each
// described and searched by the detector, its candidate verified, accepted loops added to the
// pose graph beside the odometry edges, and the graph optimised. Every frame follows its
// keyframe: its optimised pose is its keyframe's optimised pose times the odometry from it.
//
// Two ways to use the correction (rebuild_map): with it, the odometry continues in the
// corrected frame - the caller rebuilds its map from keyframeScans() at their optimised poses
// and moves its pose history by Update::correction; without it the online odometry is left
// as it is and only optimizedPoses() are corrected.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/scan.hpp"
#include "loop_closure/detector.hpp"
#include "loop_closure/loop_closure_config.hpp"
#include "loop_closure/optimizer.hpp"
#include "loop_closure/pose_graph.hpp"
#include "loop_closure/verifier.hpp"

namespace lidarmesh {

// One proposed loop and what became of it (a row of loops.csv).
struct LoopRecord {
    std::size_t query_frame = 0, candidate_frame = 0;
    std::size_t query_keyframe = 0, candidate_keyframe = 0;
    double score = 0.0, yaw = 0.0;  // the detector's distance and yaw prior [rad]
    LoopVerification verification;
    bool optimized = false;  // it started an optimisation at once
};

struct LoopClosureTimes {
    double search_s = 0.0;        // descriptors and candidate search
    double verification_s = 0.0;  // registration of the candidates
    double optimization_s = 0.0;  // the pose graph solves
    double keep_s = 0.0;          // keyframe scans kept for a rebuild (rebuild_map, rebuild_mesh)
    std::size_t optimizations = 0;
};

class LoopCloser {
public:
    // Builds the three stages (ConfigError on a bad section, naming its key).
    explicit LoopCloser(const LoopClosureConfig& config);
    // The section with every default filled in, as it runs.
    YAML::Node resolved() const;
    const LoopClosureConfig& config() const { return config_; }

    struct Update {
        bool optimized = false;
        // With rebuild_map: how the caller's frame moves, new = correction * old; identity
        // otherwise.
        SE3 correction;
        bool correct = false;  // the caller must apply `correction` and rebuild its map
    };
    // After frame `frame` is registered at `pose` (in the caller's current frame), with the
    // scan its map integrated (sensor frame).
    Update addFrame(std::size_t frame, const SE3& pose, const Scan& mapped);
    // With rebuild_map or rebuild_mesh a keyframe keeps its mapped scan, or what `keep` makes
    // of it (the map's keyframeScan(): the rays a TSDF casts); set before the first frame.
    void keepScansAs(std::function<Scan(const Scan&)> keep) { keep_ = std::move(keep); }
    // A last optimisation when loops were added since the last one.
    void finish();

    // One pose a frame added, each following its keyframe.
    std::vector<SE3> optimizedPoses() const;
    const std::vector<Keyframe>& keyframes() const { return keyframes_; }
    const std::vector<LoopRecord>& loops() const { return loops_; }
    const LoopClosureTimes& times() const { return times_; }
    const PoseGraph& graph() const { return graph_; }
    // The scan of keyframe k as its map integrated it, for a rebuild.
    Scan keyframeScan(std::size_t k) const;
    // Keyframes whose current pose lies within rebuild_radius of keyframe `centre`, in order.
    std::vector<std::size_t> keyframesNear(std::size_t centre) const;
    std::size_t acceptedLoops() const;

private:
    void addKeyframe(std::size_t frame, const SE3& pose, const Scan& mapped);
    void optimize();

    LoopClosureConfig config_;
    std::unique_ptr<LoopDetector> detector_;
    std::unique_ptr<LoopVerifier> verifier_;
    std::unique_ptr<PoseGraphOptimizer> optimizer_;
    std::function<Scan(const Scan&)> keep_;
    YAML::Node resolved_;

    std::vector<Keyframe> keyframes_;
    // Each keyframe's pose in the caller's frame as the odometry continues from it.
    std::vector<SE3> anchors_;
    PoseGraph graph_;
    struct FrameLink {
        std::size_t keyframe;
        SE3 relative;  // anchor^-1 * pose
    };
    std::vector<FrameLink> frames_;
    std::vector<LoopRecord> loops_;
    LoopClosureTimes times_;
    SE3 last_pose_;
    double travelled_ = 0.0, since_keyframe_ = 0.0;
    bool pending_ = false;  // loop edges added since the last optimisation
};

}  // namespace lidarmesh
