#include "sim/simulate_sequence.hpp"

#include <algorithm>
#include <chrono>

#include "sim/observed_surface.hpp"
#include "sim/sequence_output.hpp"
#include "sim/simulator.hpp"

namespace lidarmesh::sim {

namespace {
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}
}  // namespace

SimulationSummary simulateSequence(const SimulationConfig& config, const std::string& out_dir,
                                   const FrameCallback& on_frame, const OutputOptions& output) {
    const auto start = Clock::now();
    const OutputOptions options = output.resolved(config);
    const Simulator sim(config);
    const auto out_ptr = makeSequenceOutput(options, out_dir, sim.sensorPose(0.0).inverse());
    SequenceOutput& out = *out_ptr;
    const GroundTruthConfig& gt = config.ground_truth;
    ObservedSurface observed(gt.cell);

    SimulationSummary summary;
    summary.frames = sim.numFrames();
    Trajectory poses;
    Measurement m, dense;  // reused: fresh memory is slow on these machines
    for (std::size_t i = 0; i < summary.frames; ++i) {
        const auto scan_start = Clock::now();
        sim.frame(i, m);
        summary.scan_seconds += secondsSince(scan_start);
        out.writeScan(i, m.scan);
        summary.points += m.scan.size();
        if (gt.enabled) {
            observed.add(m.observed, static_cast<int>(i));
            if (gt.dense_every > 0 && i % static_cast<std::size_t>(gt.dense_every) == 0) {
                sim.densePass(i, dense);
                observed.add(dense.observed, static_cast<int>(i));
            }
        }
        poses.poses.push_back(sim.sensorPose(sim.frameTime(i)));
        poses.stamps.push_back(sim.frameTime(i));
        if (on_frame) on_frame(i + 1, summary.frames);
    }
    out.writePoses(poses);
    out.writeWorld(sim.world().static_mesh);
    if (gt.enabled) {
        const double range = gt.max_range > 0.0 ? std::min(gt.max_range, sim.sensor().maxRange())
                                                : sim.sensor().maxRange();
        const GroundTruthCloud cloud =
            observed.sample(sim.world().static_mesh, sim.staticScene(), gt.spacing, range);
        out.writeGroundTruth(cloud);
        summary.ground_truth_points = cloud.points.size();
    }
    summary.static_triangles = sim.world().static_mesh.triangles.size();
    summary.moving_objects = sim.world().moving.size();
    const std::vector<double> distances = poses.distances();
    summary.path_length = distances.empty() ? 0.0 : distances.back();
    out.writeConfig(config, summary);
    summary.seconds = secondsSince(start);
    return summary;
}

}  // namespace lidarmesh::sim
