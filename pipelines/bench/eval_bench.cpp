// Map-evaluation benchmarks on the simulated city's static mesh (the Mai City protocol's
// workload: 10^7 mesh samples against a ground-truth cloud of similar size):
//   BM_EvalMap        - evaluateMap, N model points (2 cm noise) vs N ground-truth points,
//                       both area-uniform on the city mesh; Args: N, resolution in mm (0 =
//                       none; 10 = Mai City's 1 cm, which at these densities keeps nearly all).
//   BM_EvalMeshSample - sampleMeshUniformly, N samples.
//   BM_EvalDownsample - voxelMeanDownsample of N points at 1 cm.
//   BM_EvalNearest    - one direction: the kd-tree of N points and N nearest-neighbour queries
//                       (Arg 1: on all cores; the build itself is single-threaded).
//   lidarmesh bench --benchmark_filter=Eval

#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/kdtree.hpp"
#include "eval/map_metrics.hpp"
#include "sim/simulator.hpp"

namespace {

using namespace lidarmesh;

const TriangleMesh& cityMesh() {
    static const TriangleMesh mesh = sim::buildWorld(sim::SimulationConfig{}).static_mesh;
    return mesh;
}

// N area-uniform points on the city, each moved by Gaussian noise of `noise` m per axis.
std::vector<Eigen::Vector3d> cityPoints(std::size_t n, unsigned seed, double noise) {
    std::vector<Eigen::Vector3d> points = sampleMeshUniformly(cityMesh(), n, seed);
    if (noise > 0.0) {
        std::mt19937 rng(seed);
        std::normal_distribution<double> g(0.0, noise);
        for (auto& p : points) p += Eigen::Vector3d(g(rng), g(rng), g(rng));
    }
    return points;
}

void BM_EvalMap(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const std::vector<Eigen::Vector3d> truth = cityPoints(n, 1, 0.0);
    const std::vector<Eigen::Vector3d> model = cityPoints(n, 2, 0.02);
    MapMetricsConfig config;
    config.resolution = static_cast<double>(state.range(1)) * 1e-3;
    MapMetrics m;
    for (auto _ : state) {
        m = evaluateMap(model, truth, config);
        benchmark::DoNotOptimize(m.fscore);
    }
    state.counters["model_pts"] = static_cast<double>(m.reconstruction_points);
    state.counters["gt_pts"] = static_cast<double>(m.ground_truth_points);
    state.counters["acc_mm"] = 1e3 * m.accuracy;
}
BENCHMARK(BM_EvalMap)
    ->Args({1000000, 0})
    ->Args({1000000, 10})
    ->Args({10000000, 0})
    ->Args({10000000, 10})
    ->Unit(benchmark::kSecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);

void BM_EvalMeshSample(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const TriangleMesh& mesh = cityMesh();
    for (auto _ : state) {
        const auto samples = sampleMeshUniformly(mesh, n, 0);
        benchmark::DoNotOptimize(samples.data());
    }
    state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}
BENCHMARK(BM_EvalMeshSample)
    ->Arg(10000000)
    ->Unit(benchmark::kSecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);

void BM_EvalDownsample(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const std::vector<Eigen::Vector3d> points = cityPoints(n, 1, 0.0);
    std::size_t kept = 0;
    for (auto _ : state) {
        kept = voxelMeanDownsample(points, 0.01).size();
        benchmark::DoNotOptimize(kept);
    }
    state.counters["kept"] = static_cast<double>(kept);
}
BENCHMARK(BM_EvalDownsample)
    ->Arg(10000000)
    ->Unit(benchmark::kSecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);

void BM_EvalNearest(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const std::vector<Eigen::Vector3d> truth = cityPoints(n, 1, 0.0);
    const std::vector<Eigen::Vector3d> model = cityPoints(n, 2, 0.02);
    std::vector<double> d(n);
    for (auto _ : state) {
        const KdTree3d tree(truth);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              for (std::size_t i = r.begin(); i != r.end(); ++i) {
                                  std::size_t index = 0;
                                  tree.nearest(model[i], index, d[i]);
                              }
                          });
        benchmark::DoNotOptimize(d.data());
    }
}
BENCHMARK(BM_EvalNearest)
    ->Arg(10000000)
    ->Unit(benchmark::kSecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
