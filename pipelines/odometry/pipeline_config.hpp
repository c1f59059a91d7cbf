#pragma once
// The YAML of a pipeline, checked key by key: the stage sections are kept as nodes (each is
// read by its registry when the pipeline is built), the plain sections as Config structs.
//
//   preprocess:   {min_range, max_range, voxel, deskew, sweep_period, deskew_reference,
//                  map_points}
//   normals:      {type: range_image | pca | none, ...}
//   registration: {association: {type, ...}, metric: {type, ...}, kernel: {type, ...},
//                  solver: {max_iterations, convergence},
//                  gate: {adaptive, initial, min_motion, max_range, sigmas}}
//   bootstrap:    {scans, association: {type, ...}, map: {type: last_scan | points, ...}}
//   tracking:     {min_correspondences, max_jump}
//   map:          {type: points | ..., ...}
//   poses:        {source: estimated | ground_truth}
//   loop_closure: optional: {keyframe_distance, ..., detector: {type: scan_context, ...},
//                  verifier: {type: icp, ...}, optimizer: {type: ceres_pose_graph, ...}}
//                  (loop_closure/loop_closure_config.hpp); absent: no loop closure
//   plugins:      optional: stage plugins to load first, [libmy_stage.so, ...] (plugins.hpp)
//   base:         optional: another pipeline file that this one changes (config_layers.hpp)

#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config.hpp"
#include "core/config_node.hpp"
#include "loop_closure/loop_closure_config.hpp"
#include "registration/adaptive_gate.hpp"
#include "registration/gauss_newton.hpp"

namespace lidarmesh {

struct PreprocessConfig : Config<PreprocessConfig> {
    double min_range = 2.0;    // metres; drops returns from the vehicle itself
    double max_range = 100.0;  // metres
    double voxel = 0.0;        // metres; > 0 downsamples the registration source
    // Motion compensation with the constant-velocity motion (core/deskew.hpp): "times" uses
    // the scan's per-point times, "azimuth" derives them from each point's direction (KITTI's
    // scans have no times). PUMA does not deskew.
    std::string deskew = "none";
    double sweep_period = 0.1;  // seconds per sweep (and between frames)
    // The fraction of the sweep the frame's pose refers to: the middle (0.5), as KISS-ICP, is
    // what an undeskewed scan registers to, so the first frames (before a motion estimate
    // exists) agree with the rest; 0 = the sweep start (the simulator's ground truth).
    double deskew_reference = 0.5;
    // What the map integrates: every point of the scan (PUMA meshes them all), or the
    // registration source, voxel-averaged (KISS-ICP's map takes the downsampled frame).
    std::string map_points = "scan";
    template <class V>
    void fields(V& v) {
        v("min_range", min_range, "drop points closer than this [m]");
        v("max_range", max_range, "drop points farther than this [m]");
        v("voxel", voxel, "voxel size of the registration source [m], 0 = full scan");
        v("deskew", deskew, Choices{"none", "times", "azimuth"},
          "motion compensation of the sweep");
        v("sweep_period", sweep_period, "seconds per sweep");
        v("deskew_reference", deskew_reference,
          "fraction of the sweep the pose refers to (0 = its start)");
        v("map_points", map_points, Choices{"scan", "source"},
          "what the map integrates: every scan point, or the registration source");
    }
    void validate(const ConfigNode& node) const {
        require(min_range >= 0.0, node, "min_range", ">= 0", min_range);
        require(max_range > min_range, node, "max_range", "> min_range", max_range);
        require(voxel >= 0.0, node, "voxel", ">= 0", voxel);
        require(sweep_period > 0.0, node, "sweep_period", "> 0", sweep_period);
        require(deskew_reference >= 0.0 && deskew_reference <= 1.0, node, "deskew_reference",
                "in [0, 1]", deskew_reference);
    }
};

// Lost-track detection (PUMA's reference code): too few correspondences, or a pose that jumps
// far from the constant-velocity prediction, falls back to frame-to-frame ICP.
struct TrackingConfig : Config<TrackingConfig> {
    int min_correspondences = 1000;
    double max_jump = 0.4;  // metres from the prediction
    template <class V>
    void fields(V& v) {
        v("min_correspondences", min_correspondences, "fewer pairs means the track is lost");
        v("max_jump", max_jump, "a larger distance from the prediction means lost [m]");
    }
    void validate(const ConfigNode& node) const {
        require(min_correspondences >= 6, node, "min_correspondences", ">= 6", min_correspondences);
        require(max_jump > 0.0, node, "max_jump", "> 0", max_jump);
    }
};

// Where each frame's pose comes from. `ground_truth` skips registration and integrates every
// scan at the data's ground-truth pose: the map-only experiment of PUMA's Table I ("map
// accuracy with ground-truth poses"), and the PPM paper's static wall.
struct PosesConfig : Config<PosesConfig> {
    std::string source = "estimated";
    template <class V>
    void fields(V& v) {
        v("source", source, Choices{"estimated", "ground_truth"},
          "estimated: register every scan; ground_truth: map at the data's poses");
    }
    bool groundTruth() const { return source == "ground_truth"; }
};

struct PipelineConfig {
    PreprocessConfig preprocess;
    ConfigNode normals;
    ConfigNode association;
    ConfigNode metric;
    ConfigNode kernel;
    SolverConfig solver;
    AdaptiveGateConfig gate;
    int bootstrap_scans = 0;  // frame-to-frame ICP for the first N scans
    ConfigNode bootstrap_association;
    // What the bootstrap (and the lost-track fallback) registers against: the previous scan
    // (PUMA's frame-to-frame ICP) or any map of points, e.g. a voxel map of the recent scans.
    ConfigNode bootstrap_map;
    TrackingConfig tracking;
    ConfigNode map;
    PosesConfig poses;
    // Loop closure and pose-graph SLAM; absent unless the YAML has a loop_closure section.
    std::optional<LoopClosureConfig> loop_closure;
    // Absolute paths of the stage plugins the pipeline loads before it builds its stages.
    std::vector<std::string> plugins;

    // Rejects unknown sections and keys (quoting file and line); stage types are checked when
    // the pipeline is built. Relative plugin paths are looked for in `relative_to` (the YAML's
    // folder; "" = the working directory), then in the plugin directories.
    static PipelineConfig fromYaml(const ConfigNode& root, const std::string& relative_to = "");
    // A file may start from another: `base: puma.yaml` (core/config_layers.hpp).
    static PipelineConfig load(const std::string& file);
};

// Stage types used when a section omits `type`.
namespace default_stage {
inline constexpr const char* normals = "range_image";
inline constexpr const char* association = "point_map";
inline constexpr const char* metric = "point_to_plane";
inline constexpr const char* kernel = "huber";
inline constexpr const char* bootstrap_association = "point_map";
inline constexpr const char* bootstrap_map = "last_scan";
inline constexpr const char* map = "points";
}  // namespace default_stage

}  // namespace lidarmesh
