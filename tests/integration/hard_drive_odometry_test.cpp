// The simulated drive that reproduces what real drives did to the frame-to-mesh odometry:
// configs/sim/city_hard.yaml (motion distortion, traffic, foliage, clutter by the curbs), its
// first 40 frames (the straight before the first turn). With PUMA's own ICP (point-to-plane,
// Huber at 0.5 m) and a solver that stops only on a small step (solver.stop_on_cycle: false,
// as PUMA's reference code), realtime.yaml's registration ends at its 15-iteration cap on 14
// of these 39 frames (lidarmesh run on the simulated files: 10; a count near a cap moves with
// the last bits of the scans): a few ray-cast pairs flip between neighbouring triangles and
// the estimate cycles. With the solver's cycle stop PUMA's ICP ends at the cap on none, and
// realtime.yaml's own (plane-to-plane, Geman-McClure from 0.8 to 0.1 m) on at most one, with
// no fallback, 7 mm a frame on average (the scans are not deskewed).
// The second test drives the drive's first turn (frames 118-149: the yaw rate ramps up to
// 48 deg/s and back over the 6 m steering transition) with the scans deskewed
// (configs/kitti/realtime.yaml). On all 150 frames, through lidarmesh run: deskewed, no frame
// at the cap on seeds 1 and 2, no fallback; not deskewed, 5 and 8 at the cap, all in the
// turns' ramps, where a sweep's yaw rate changes within it.

#include <catch2/catch.hpp>

#include <fstream>
#include <ostream>
#include <string>

#include "core/config_node.hpp"
#include "pipelines/odometry/odometry_pipeline.hpp"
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

std::ostream& operator<<(std::ostream& os, const DriveResult& r) {
    return os << r.at_cap << " frames at the cap, " << r.not_tracked << " not tracked, "
              << r.mean_step_error << " m a frame";
}

// `reference`: the fraction of the sweep whose pose the pipeline estimates (its
// preprocess.deskew_reference when it deskews; the sweep's start, the truth's, when not).
DriveResult drive(const std::string& config_file, const sim::Simulator& sim,
                  std::size_t first_frame = 0, double reference = 0.0) {
    OdometryPipeline pipeline(PipelineConfig::load(config_file));
    const int cap = pipeline.resolvedConfig()["registration"]["solver"]["max_iterations"].as<int>();
    const double offset = reference * sim.sensor().period();
    auto truthAt = [&](std::size_t i) { return sim.sensorPose(sim.frameTime(i) + offset); };
    const SE3 first = truthAt(first_frame);
    DriveResult out;
    sim::Measurement m;
    for (std::size_t i = first_frame; i < sim.numFrames(); ++i) {
        sim.frame(i, m);
        const FrameResult r = pipeline.processFrame(m.scan);
        if (i == first_frame) continue;
        if (r.iterations >= cap) ++out.at_cap;
        if (r.status != TrackStatus::Tracked) ++out.not_tracked;
        const SE3 truth = first.inverse() * truthAt(i);
        const SE3 truth_prev = first.inverse() * truthAt(i - 1);
        const auto& poses = pipeline.poses();
        const std::size_t k = i - first_frame;
        const SE3 step = poses[k - 1].inverse() * poses[k];
        out.mean_step_error +=
            ((truth_prev.inverse() * truth).inverse() * step).translation().norm();
    }
    out.mean_step_error /= static_cast<double>(sim.numFrames() - first_frame - 1);
    return out;
}

}  // namespace

TEST_CASE("the hard simulated drive: the ICP converges where a solver without its cycle stop caps",
          "[integration][realtime][sim]") {
    sim::SimulationConfig c =
        sim::readSimulationConfig(ConfigNode::load(test::shippedConfig("sim/city_hard.yaml")));
    c.frames = 40;
    c.ground_truth.enabled = false;
    const sim::Simulator sim(c);

    const std::string realtime = test::shippedConfig("realtime.yaml");
    const DriveResult now = drive(realtime, sim);
    INFO("realtime.yaml: " << now);
    CHECK(now.at_cap <= 1);
    CHECK(now.not_tracked == 0);
    CHECK(now.mean_step_error < 0.01);

    // The same pipeline with PUMA's own ICP, and a solver that stops only on a small step
    // (PUMA's reference): the drive shows the symptom it was made for. With the solver's
    // limit-cycle stop (the default), PUMA's ICP converges here too.
    const auto dir = test::scratchDir("hard_drive_odometry");
    auto pumaIcp = [&](const std::string& name, bool stop_on_cycle) {
        const std::string file = (dir / name).string();
        std::ofstream(file) << "base: " << realtime << "\n"
                            << "registration:\n"
                            << "  metric: {type: point_to_plane}\n"
                            << "  kernel: {type: huber, scale: 0.5}\n"
                            << "  solver: {max_iterations: 15, convergence: 1.0e-3, "
                            << "stop_on_cycle: " << (stop_on_cycle ? "true" : "false") << "}\n";
        return file;
    };
    const DriveResult before = drive(pumaIcp("puma_icp_reference.yaml", false), sim);
    INFO("PUMA's ICP, no cycle stop: " << before);
    CHECK(before.at_cap >= 4);
    const DriveResult cycles = drive(pumaIcp("puma_icp.yaml", true), sim);
    INFO("PUMA's ICP: " << cycles);
    CHECK(cycles.at_cap <= 1);
    CHECK(cycles.not_tracked == 0);
    std::filesystem::remove_all(dir);
}

TEST_CASE("the hard simulated drive: deskewed realtime.yaml converges through a 48 deg/s turn",
          "[integration][realtime][sim]") {
    sim::SimulationConfig c =
        sim::readSimulationConfig(ConfigNode::load(test::shippedConfig("sim/city_hard.yaml")));
    c.frames = 150;
    c.ground_truth.enabled = false;
    const sim::Simulator sim(c);
    // The poses are those of the middle of each sweep (deskew_reference 0.5).
    const DriveResult turn = drive(test::shippedConfig("kitti/realtime.yaml"), sim, 118, 0.5);
    INFO("kitti/realtime.yaml in the turn: " << turn);
    CHECK(turn.at_cap <= 1);
    CHECK(turn.not_tracked == 0);
    CHECK(turn.mean_step_error < 0.025);  // 17 mm measured; frame_to_map.yaml's is larger
}
