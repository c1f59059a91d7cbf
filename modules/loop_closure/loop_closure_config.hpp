#pragma once
// The `loop_closure:` section of a pipeline YAML (absent: no loop closure, the pipeline as
// before). Its own keys, and one stage section each for the detector, the verifier and the
// optimizer, each picked by `type` from its registry (registry.cpp):
//
//   loop_closure:
//     keyframe_distance: 2.0    # a keyframe every this many metres of travel
//     optimize_above: 0.05      # an accepted loop farther than this from the graph's estimate
//                               # is optimised at once; nearer ones wait for the run's end
//     rebuild_map: true         # after an optimisation, rebuild the map from the keyframes
//     rebuild_radius: 100.0     # ... within this distance of the sensor
//     rebuild_mesh: false       # at the end, re-fuse the surface map from every keyframe at
//                               # its optimised pose (maps that can: tsdf_blocks)
//     detector:  {type: scan_context, ...}
//     verifier:  {type: icp, ...}
//     optimizer: {type: ceres_pose_graph, ...}

#include "core/config.hpp"
#include "core/config_node.hpp"

namespace lidarmesh {

struct LoopClosureConfig : Config<LoopClosureConfig> {
    double keyframe_distance = 2.0;  // m
    double optimize_above = 0.05;    // m
    bool rebuild_map = true;
    double rebuild_radius = 100.0;  // m
    bool rebuild_mesh = false;
    ConfigNode detector, verifier, optimizer;
    ConfigNode node;  // the section itself, for errors found when the pipeline is built

    template <class V>
    void fields(V& v) {
        v("keyframe_distance", keyframe_distance, "a keyframe every this many metres [m]");
        v("optimize_above", optimize_above,
          "optimise at once when an accepted loop is farther than this from the graph [m]");
        v("rebuild_map", rebuild_map,
          "rebuild the map from the keyframes at their corrected poses after an optimisation");
        v("rebuild_radius", rebuild_radius, "keyframes within this of the sensor rebuild it [m]");
        v("rebuild_mesh", rebuild_mesh,
          "at the end of the run, re-fuse the surface map (tsdf_blocks) from every keyframe at "
          "its optimised pose: mesh.ply is that mesh");
    }
    void validate(const ConfigNode& node) const {
        require(keyframe_distance > 0.0, node, "keyframe_distance", "> 0", keyframe_distance);
        require(optimize_above >= 0.0, node, "optimize_above", ">= 0", optimize_above);
        require(rebuild_radius > 0.0, node, "rebuild_radius", "> 0", rebuild_radius);
    }

    // The section with its stage sections kept as nodes (built by LoopCloser).
    static LoopClosureConfig parse(const ConfigNode& node) {
        LoopClosureConfig c = fromYaml(node, {"detector", "verifier", "optimizer"});
        c.detector = node["detector"];
        c.verifier = node["verifier"];
        c.optimizer = node["optimizer"];
        c.node = node;
        return c;
    }
};

namespace default_stage {
inline constexpr const char* loop_detector = "scan_context";
inline constexpr const char* loop_verifier = "icp";
inline constexpr const char* loop_optimizer = "ceres_pose_graph";
}  // namespace default_stage

}  // namespace lidarmesh
