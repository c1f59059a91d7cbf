// The simulated drive that reproduces what real drives did to the frame-to-mesh odometry:
// configs/sim/city_hard.yaml (motion distortion, traffic, foliage, clutter by the curbs), its
// first 40 frames (the straight before the first turn). With PUMA's own ICP (point-to-plane,
// Huber at 0.5 m) realtime.yaml's registration ends at its 15-iteration cap on 9 of these 39
// frames (lidarmesh run on the simulated files: 9); with realtime.yaml's (plane-to-plane,
// Geman-McClure from 0.8 to 0.1 m) on at most one (run: none; here, on the scans in double
// precision: one), with no fallback, 7 mm a frame on average (the scans are not deskewed).
// On all 150 frames: 6 frames at the cap, all in the 48 deg/s turn of frames 129-149, where
// frame_to_map.yaml ends at its cap too.

#include <catch2/catch.hpp>

#include <fstream>
#include <string>

#include "core/config_node.hpp"
#include "pipelines/odometry_pipeline.hpp"
#include "sim/simulation_config.hpp"
#include "sim/simulator.hpp"
#include "support/test_data.hpp"

using namespace lidarmesh;

namespace {

struct DriveResult {
    int at_cap = 0;
    int not_tracked = 0;
    double mean_step_error = 0.0;  // m, per frame
};

DriveResult drive(const std::string& config_file, const sim::Simulator& sim) {
    OdometryPipeline pipeline(PipelineConfig::load(config_file));
    const int cap = pipeline.resolvedConfig()["registration"]["solver"]["max_iterations"].as<int>();
    const SE3 first = sim.sensorPose(sim.frameTime(0));
    DriveResult out;
    sim::Measurement m;
    for (std::size_t i = 0; i < sim.numFrames(); ++i) {
        sim.frame(i, m);
        const FrameResult r = pipeline.processFrame(m.scan);
        if (i == 0) continue;
        if (r.iterations >= cap) ++out.at_cap;
        if (r.status != TrackStatus::Tracked) ++out.not_tracked;
        const SE3 truth = first.inverse() * sim.sensorPose(sim.frameTime(i));
        const SE3 truth_prev = first.inverse() * sim.sensorPose(sim.frameTime(i - 1));
        const auto& poses = pipeline.poses();
        const SE3 step = poses[i - 1].inverse() * poses[i];
        out.mean_step_error +=
            ((truth_prev.inverse() * truth).inverse() * step).translation().norm();
    }
    out.mean_step_error /= static_cast<double>(sim.numFrames() - 1);
    return out;
}

}  // namespace

TEST_CASE("the hard simulated drive: realtime.yaml converges where PUMA's ICP hits the cap",
          "[integration][realtime][sim]") {
    sim::SimulationConfig c =
        sim::readSimulationConfig(ConfigNode::load(test::shippedConfig("sim/city_hard.yaml")));
    c.frames = 40;
    c.ground_truth.enabled = false;
    const sim::Simulator sim(c);

    const std::string realtime = test::shippedConfig("realtime.yaml");
    const DriveResult now = drive(realtime, sim);
    INFO("realtime.yaml: " << now.at_cap << " frames at the cap, " << now.not_tracked
                           << " not tracked, " << now.mean_step_error << " m a frame");
    CHECK(now.at_cap <= 1);
    CHECK(now.not_tracked == 0);
    CHECK(now.mean_step_error < 0.01);

    // The same pipeline with PUMA's own ICP: the drive shows the symptom it was made for.
    const auto dir = test::scratchDir("hard_drive_odometry");
    const std::string puma_icp = (dir / "puma_icp.yaml").string();
    std::ofstream(puma_icp) << "base: " << realtime << "\n"
                            << "registration:\n"
                            << "  metric: {type: point_to_plane}\n"
                            << "  kernel: {type: huber, scale: 0.5}\n"
                            << "  solver: {max_iterations: 15, convergence: 1.0e-3}\n";
    const DriveResult before = drive(puma_icp, sim);
    INFO("PUMA's ICP: " << before.at_cap << " frames at the cap, " << before.not_tracked
                        << " not tracked, " << before.mean_step_error << " m a frame");
    CHECK(before.at_cap >= 4);
    std::filesystem::remove_all(dir);
}
