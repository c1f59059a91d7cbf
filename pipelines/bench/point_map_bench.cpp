// Frame-to-map ICP stage benchmarks on simulated city scans (HDL-64E, ~125k points): a
// map: points of frame_to_map.yaml's size (0.5 m voxels, 20 points) built from every point of
// the ten scans before, at their true poses, and the next scan's 0.25 m voxel source:
//   BM_OdometryPointMapSearch/<association> - one association of the source: point_map
//       (kd-tree, built once here, excluded), voxel_hash (the map's own hash), and
//       voxel_hash_sorted (the queries sorted by 4 m cells first: does the search wait on
//       cache misses? measured: no)
//   BM_OdometryPointMapIndex               - what point_map pays each scan before searching:
//       flatten the map and build its kd-tree (voxel_hash pays nothing)
//   BM_OdometryPointMapRegistration/<association> - all ICP iterations from the
//       constant-velocity prediction, kd-tree build included for point_map
//   BM_OdometryPointMapUpdate               - integrate one full scan and crop the map
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>

#include "association/association.hpp"
#include "core/kdtree.hpp"
#include "core/scan_filters.hpp"
#include "maps/voxel_point_map.hpp"
#include "normals/range_image_normals.hpp"
#include "registration/gauss_newton.hpp"
#include "registration/kernels/robust_kernels.hpp"
#include "registration/metrics/point_to_plane.hpp"
#include "sim/simulator.hpp"

namespace {

using namespace lidarmesh;

constexpr std::size_t kMapScans = 10;

struct PointMapCase {
    std::vector<Scan> scans;  // kMapScans + 1 cropped scans with range-image normals
    std::vector<SE3> poses;   // their true poses
    Scan source;              // the last scan at 0.25 m voxels
    std::unique_ptr<VoxelPointMap> map;
};

const PointMapCase& pointMapCase() {
    static const PointMapCase c = [] {
        sim::SimulationConfig sc;
        sc.frames = static_cast<int>(kMapScans) + 12;
        sc.ground_truth.enabled = false;
        const sim::Simulator sim(sc);
        const RangeImageNormals normals{RangeImageNormals::Config{}};
        PointMapCase out;
        out.map = std::make_unique<VoxelPointMap>(VoxelPointMap::Config{});
        for (std::size_t i = 10; i <= 10 + kMapScans; ++i) {
            Scan s = cropRange(sim.frame(i).scan, 2.0, 100.0);
            normals.compute(s);
            out.poses.push_back(sim.sensorPose(sim.frameTime(i)));
            out.scans.push_back(s);
            if (i < 10 + kMapScans) out.map->integrate(s, out.poses.back());
        }
        out.source = voxelDownsample(out.scans.back(), 0.25);
        return out;
    }();
    return c;
}

std::unique_ptr<Association> association(const char* type) {
    return associationRegistry().create(ConfigNode::parse(std::string("type: ") + type));
}

void BM_OdometryPointMapSearch(benchmark::State& state, const char* type, bool sorted) {
    const PointMapCase& c = pointMapCase();
    const auto assoc = association(type);
    assoc->setTarget(c.map->target());
    std::vector<Eigen::Vector3d> world(c.source.size());
    for (std::size_t i = 0; i < world.size(); ++i) world[i] = c.poses.back() * c.source.points[i];
    if (sorted) {
        std::sort(world.begin(), world.end(),
                  [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
                      const Voxel va = voxelOf(a, 4.0), vb = voxelOf(b, 4.0);
                      if (va.x() != vb.x()) return va.x() < vb.x();
                      if (va.y() != vb.y()) return va.y() < vb.y();
                      if (va.z() != vb.z()) return va.z() < vb.z();
                      return a.x() < b.x();
                  });
    }
    Correspondences pairs;
    for (auto _ : state) {
        assoc->associate(world, c.poses.back().translation(), pairs);
        benchmark::DoNotOptimize(pairs.source.data());
    }
    state.counters["queries/s"] =
        benchmark::Counter(double(world.size()), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["pairs"] = double(pairs.size());
    state.counters["map points"] = double(c.map->target().voxels->numPoints());
}
BENCHMARK_CAPTURE(BM_OdometryPointMapSearch, voxel_hash_sorted, "voxel_hash", true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_OdometryPointMapSearch, point_map, "point_map", false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_OdometryPointMapSearch, voxel_hash, "voxel_hash", false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_OdometryPointMapIndex(benchmark::State& state) {
    const PointMapCase& c = pointMapCase();
    for (auto _ : state) {
        const PointCloud cloud = c.map->target().voxels->toCloud();
        const KdTree3d tree(cloud.points);
        benchmark::DoNotOptimize(tree.size());
    }
}
BENCHMARK(BM_OdometryPointMapIndex)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OdometryPointMapRegistration(benchmark::State& state, const char* type) {
    const PointMapCase& c = pointMapCase();
    const PointToPlane metric(PointToPlane::Config{});
    KernelScaleConfig scale;
    scale.scale = 0.5;
    const HuberKernel kernel(scale);
    const std::size_t n = c.poses.size();
    const SE3 prediction = c.poses[n - 2] * (c.poses[n - 3].inverse() * c.poses[n - 2]);
    RegistrationResult r;
    for (auto _ : state) {
        const auto assoc = association(type);
        assoc->setTarget(c.map->target());
        r = registerScan(c.source.points, c.source.normals, c.source.origin, prediction,
                         {*assoc, metric, kernel}, SolverConfig{});
        benchmark::DoNotOptimize(r.pose);
    }
    const SE3 err = c.poses.back().inverse() * r.pose;
    state.counters["iterations"] = r.iterations;
    state.counters["points"] = double(c.source.size());
    state.counters["err mm"] = 1e3 * err.translation().norm();
}
BENCHMARK_CAPTURE(BM_OdometryPointMapRegistration, point_map, "point_map")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_OdometryPointMapRegistration, voxel_hash, "voxel_hash")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_OdometryPointMapUpdate(benchmark::State& state) {
    const PointMapCase& c = pointMapCase();
    for (auto _ : state) {
        state.PauseTiming();
        VoxelPointMap map(VoxelPointMap::Config{});
        for (std::size_t i = 0; i + 2 < c.scans.size(); ++i) map.integrate(c.scans[i], c.poses[i]);
        state.ResumeTiming();
        map.integrate(c.scans[c.scans.size() - 2], c.poses[c.scans.size() - 2]);
        benchmark::DoNotOptimize(map.memoryBytes());
    }
    state.counters["points"] = double(c.scans.back().size());
}
BENCHMARK(BM_OdometryPointMapUpdate)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
