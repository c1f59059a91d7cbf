// Real HDL-64E scans (../shared/data/hdl64_clip0-7: 8 scans, no ground truth): lidarmesh's
// frame-to-frame and frame-to-map point-to-plane ICP against an independent reference, a run
// of Open3D's point-to-plane ICP on the same scans (voxel 0.25 m, max correspondence 1 m,
// Huber 0.5; tests/fixtures, written by scripts/kitti_open3d_reference.py). Nothing here is
// tuned to these scans: the configurations are the shipped configs/kitti/*.yaml (the generic
// ones plus deskewing, which these scans need). Without ground truth, what can be checked is
// that every frame is tracked and that independent registrations agree: the clip's README
// measures three ICPs within 1-3 cm of each other a frame. Measured: 6.9 mm (frame to frame)
// and 8.4 mm (frame to map) a frame from the reference. And the ground-truth-free map
// consistency (evaluate consistency, on the raw scans): frame to map builds a crisper map
// than the reference's trajectory (mean map entropy -3.559 against -3.530; realtime.yaml
// -3.621); frame to frame -3.490 (it registers deskewed scans, the map is of raw ones).
#include <algorithm>
#include <filesystem>

#include <catch2/catch.hpp>

#include "eval/odometry_metrics.hpp"
#include "io/scan_source.hpp"
#include "io/trajectory_io.hpp"
#include "pipelines/evaluation/scan_map_consistency.hpp"
#include "pipelines/odometry/odometry_pipeline.hpp"
#include "pipelines/odometry/pipeline_config.hpp"
#include "pipelines/odometry/run_sequence.hpp"
#include "support/test_data.hpp"

using namespace lidarmesh;

namespace {

Trajectory runConfig(const std::string& config, const std::string& tag, const std::string& data,
                     std::string* out_dir = nullptr) {
    RunOptions o;
    o.config_file = std::string(LIDARMESH_SOURCE_DIR) + "/configs/" + config;
    o.data = data;
    o.out_dir = test::scratchDir(tag).string();
    o.progress = false;
    const RunSummary s = runSequence(o);
    REQUIRE(s.frames == 8);
    CHECK(s.lost_frames == 0);
    if (out_dir) *out_dir = o.out_dir;
    return readKittiPoses(o.out_dir + "/poses.txt");
}

Trajectory openThreeDReference() {
    return readKittiPoses(std::string(LIDARMESH_SOURCE_DIR) +
                          "/tests/fixtures/hdl64_clip0-7_open3d_f2f.txt");
}

// Mean over frame pairs of the difference between the two trajectories' frame-to-frame
// translations [m].
double meanStepDifference(const Trajectory& a, const Trajectory& b) {
    REQUIRE(a.size() == b.size());
    return evaluateOdometry(a, b).rpe_t_mean;
}

}  // namespace

TEST_CASE("real HDL-64E clip: frame-to-frame ICP agrees with the Open3D reference",
          "[integration][kitti]") {
    const auto data = test::sharedData("hdl64_clip0-7");
    if (!data) return;
    const Trajectory ours = runConfig("kitti/frame_to_frame.yaml", "hdl64_f2f", data->string());
    const double step = meanStepDifference(ours, openThreeDReference());
    WARN("frame-to-frame against Open3D: mean step difference " << step << " m");
    CHECK(step < 0.05);
}

TEST_CASE("real HDL-64E clip: frame-to-map ICP agrees with the Open3D reference",
          "[integration][kitti]") {
    const auto data = test::sharedData("hdl64_clip0-7");
    if (!data) return;
    std::string run;
    const Trajectory ours = runConfig("kitti/frame_to_map.yaml", "hdl64_f2m", data->string(), &run);
    const double step = meanStepDifference(ours, openThreeDReference());
    WARN("frame-to-map against Open3D: mean step difference " << step << " m");
    CHECK(step < 0.05);
    // Its map is at least as crisp as the one the reference's trajectory builds.
    auto entropy = [&](const std::string& poses) {
        ScanMapConsistencyOptions o;
        o.data = data->string();
        o.poses = poses;
        return evaluateScanMapConsistency(o).mean_map_entropy;
    };
    const double mine = entropy(run + "/poses.txt");
    const double reference =
        entropy(std::string(LIDARMESH_SOURCE_DIR) + "/tests/fixtures/hdl64_clip0-7_open3d_f2f.txt");
    WARN("mean map entropy: frame to map " << mine << ", Open3D reference " << reference);
    CHECK(mine <= reference);
}

namespace {

// Every configs/*.yaml, kitti/, baselines/ and ablations/ pipeline that estimates poses (the
// PPM wall mapping integrates at ground-truth poses, which these scans lack), relative to
// configs/, sorted; `kitti` selects the kitti/ ones or all the others.
std::vector<std::string> shippedOdometryConfigs(bool kitti) {
    namespace fs = std::filesystem;
    const fs::path root = fs::path(LIDARMESH_SOURCE_DIR) / "configs";
    std::vector<std::string> configs;
    for (const char* folder : {"", "kitti", "baselines", "ablations"}) {
        if ((std::string(folder) == "kitti") != kitti) continue;
        for (const auto& e : fs::directory_iterator(root / folder)) {
            if (e.path().extension() != ".yaml") continue;
            const std::string config = fs::relative(e.path(), root).string();
            const OdometryPipeline pipeline(PipelineConfig::load((root / config).string()));
            if (!pipeline.usesGroundTruthPoses()) configs.push_back(config);
        }
    }
    std::sort(configs.begin(), configs.end());
    return configs;
}

}  // namespace

// The configurations made for these scans (deskewed) run as a user runs them: every frame,
// the map's finish (PUMA's Poisson of the window, the block mesh's final tiles) and every
// output, on real densities.
TEST_CASE("real HDL-64E clip: the KITTI configurations run whole and track every frame",
          "[integration][kitti]") {
    const auto data = test::sharedData("hdl64_clip0-7");
    if (!data) return;
    const std::vector<std::string> configs = shippedOdometryConfigs(true);
    for (const std::string& config : configs) {
        INFO(config);
        runConfig(config, "hdl64_kitti", data->string());  // 8 frames, none lost
    }
    CHECK(configs.size() >= 4);
}

// The others on the same scans, tracking only: each frame through the pipeline, none lost. The
// map's finish is left out (for the PUMA ablations, one Poisson solve of the 8-scan window at
// depth 10 each, 80 % of this test's time when it ran them whole: 598 s of CI's 642 s of
// tests at 02a3852); the simulated drives run it for each of them.
TEST_CASE("real HDL-64E clip: every other shipped odometry configuration tracks all 8 scans",
          "[integration][kitti]") {
    const auto data = test::sharedData("hdl64_clip0-7");
    if (!data) return;
    const auto source = openScanSource(data->string());
    REQUIRE(source->size() == 8);
    std::vector<Scan> scans;
    for (std::size_t i = 0; i < source->size(); ++i) scans.push_back(source->read(i).scan);
    const std::vector<std::string> configs = shippedOdometryConfigs(false);
    for (const std::string& config : configs) {
        INFO(config);
        OdometryPipeline pipeline(PipelineConfig::load(
            (std::filesystem::path(LIDARMESH_SOURCE_DIR) / "configs" / config).string()));
        std::size_t lost = 0;
        for (const Scan& scan : scans) {
            lost += pipeline.processFrame(scan).status == TrackStatus::Lost ? 1 : 0;
        }
        CHECK(lost == 0);
    }
    CHECK(configs.size() >= 21);
}
