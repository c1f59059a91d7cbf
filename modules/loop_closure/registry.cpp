// The built-in loop-closure stages: one line each.
#include "loop_closure/ceres_pose_graph.hpp"
#include "loop_closure/icp_verifier.hpp"
#include "loop_closure/scan_context_detector.hpp"

namespace lidarmesh {

Registry<LoopDetector>& loopDetectorRegistry() {
    static Registry<LoopDetector> registry = [] {
        Registry<LoopDetector> r("loop_detector");
        r.add<ScanContextDetector>("scan_context", "Scan Context (Kim and Kim, IROS 2018)");
        return r;
    }();
    return registry;
}

Registry<LoopVerifier>& loopVerifierRegistry() {
    static Registry<LoopVerifier> registry = [] {
        Registry<LoopVerifier> r("loop_verifier");
        r.add<IcpVerifier>("icp", "point-to-plane ICP of the query onto the candidate's keyframes");
        return r;
    }();
    return registry;
}

Registry<PoseGraphOptimizer>& poseGraphOptimizerRegistry() {
    static Registry<PoseGraphOptimizer> registry = [] {
        Registry<PoseGraphOptimizer> r("loop_optimizer");
        r.add<CeresPoseGraph>("ceres_pose_graph", "pose graph on SE(3), Ceres, robust loop edges");
        return r;
    }();
    return registry;
}

}  // namespace lidarmesh
