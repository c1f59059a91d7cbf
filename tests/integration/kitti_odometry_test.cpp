// Real KITTI scans (sequence 00, frames 0-7): lidarmesh's frame-to-frame point-to-plane ICP
// against a reference run of Open3D's point-to-plane ICP (voxel 0.25 m, max correspondence
// 1 m, Huber 0.5; tests/fixtures, written by scripts/kitti_open3d_reference.py). Nothing here
// is tuned to these frames: the configurations are the shipped configs/kitti/*.yaml (the
// generic ones plus deskewing, which KITTI's scans need).
//
// The finding on these frames (README, "A note on the shared KITTI frames"): every ICP
// measures 0.69-0.78 m a frame, rising steadily, where the ground truth has a constant 0.86 m,
// so both ICPs are about 13 cm a frame from the truth and within a few mm of each other.
// lidarmesh must be at least as close to the truth as the reference, in mean step error and in
// final drift. Measured: 125.3 mm / 14.49 % against Open3D's 128.0 mm / 14.76 %. (Twelve
// equally valid ICP settings spread over 126-137 mm, measured before the range-image normals'
// max_gap became 0.3, so the margin is small against that spread.)
#include <catch2/catch.hpp>

#include "eval/odometry_metrics.hpp"
#include "io/trajectory_io.hpp"
#include "pipelines/run_sequence.hpp"
#include "support/test_data.hpp"

using namespace lidarmesh;

namespace {
struct Errors {
    double mean_step_error = 0.0;  // mean over frame pairs of |relative translation error|, m
    double final_drift = 0.0;      // |t_end error| / path length
};

Errors errorsAgainst(const Trajectory& est, const Trajectory& gt) {
    REQUIRE(est.size() == gt.size());
    const OdometryErrors e = evaluateOdometry(est, gt);
    const SE3 end = gt.poses.back().inverse() * est.poses.back();
    return {e.rpe_t_mean, end.translation().norm() / e.path_length};
}

struct Run {
    Trajectory estimate;
    Trajectory truth;  // LiDAR frame, relative to the first frame, as written by the run
};

Run runConfig(const std::string& config, const std::string& tag, const std::string& data) {
    RunOptions o;
    o.config_file = std::string(LIDARMESH_SOURCE_DIR) + "/configs/" + config;
    o.data = data;
    o.sequence = "00";
    o.out_dir = test::scratchDir(tag).string();
    o.progress = false;
    const RunSummary s = runSequence(o);
    REQUIRE(s.frames == 8);
    CHECK(s.lost_frames == 0);
    return {readKittiPoses(o.out_dir + "/poses.txt"),
            readKittiPoses(o.out_dir + "/ground_truth.txt")};
}
}  // namespace

TEST_CASE("KITTI 00 frames 0-7: frame-to-frame ICP vs the Open3D reference",
          "[integration][kitti]") {
    const auto data = test::sharedData("kitti00_frames0-7");
    if (!data) return;
    const Run run = runConfig("kitti/frame_to_frame.yaml", "kitti_f2f", data->string());
    const Trajectory reference = readKittiPoses(std::string(LIDARMESH_SOURCE_DIR) +
                                                "/tests/fixtures/kitti00_frames0-7_open3d_f2f.txt");
    const Errors ours = errorsAgainst(run.estimate, run.truth);
    const Errors theirs = errorsAgainst(reference, run.truth);
    WARN("frame-to-frame vs ground truth: mean step error "
         << ours.mean_step_error << " m, drift " << 100 * ours.final_drift
         << " %; Open3D reference " << theirs.mean_step_error << " m, " << 100 * theirs.final_drift
         << " %");
    CHECK(ours.mean_step_error <= theirs.mean_step_error);
    CHECK(ours.final_drift <= theirs.final_drift);
    // And the two ICPs agree with each other far better than either agrees with the truth.
    const Errors between = errorsAgainst(run.estimate, reference);
    CHECK(between.mean_step_error < 0.05);
}

TEST_CASE("KITTI 00 frames 0-7: frame-to-map ICP", "[integration][kitti]") {
    const auto data = test::sharedData("kitti00_frames0-7");
    if (!data) return;
    const Run run = runConfig("kitti/frame_to_map.yaml", "kitti_f2m", data->string());
    const Trajectory reference = readKittiPoses(std::string(LIDARMESH_SOURCE_DIR) +
                                                "/tests/fixtures/kitti00_frames0-7_open3d_f2f.txt");
    const Errors ours = errorsAgainst(run.estimate, run.truth);
    const Errors theirs = errorsAgainst(reference, run.truth);
    WARN("frame-to-map vs ground truth: mean step error " << ours.mean_step_error << " m, drift "
                                                          << 100 * ours.final_drift << " %");
    CHECK(ours.mean_step_error <= theirs.mean_step_error);
    CHECK(ours.final_drift <= theirs.final_drift);
}
