// Simulator benchmarks: one 64-beam sweep of the city (128,000 rays), the same on one core,
// the ray casting alone, and building the city and its BVH.
//   lidarmesh bench --benchmark_filter=Sim

#include <benchmark/benchmark.h>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "sim/city_world.hpp"
#include "sim/simulator.hpp"

namespace {

using namespace lidarmesh;

// The default city and HDL-64E, built once for all the benchmarks.
const sim::Simulator& citySimulator() {
    static const sim::Simulator simulator = [] {
        sim::SimulationConfig c;
        c.frames = 100;
        return sim::Simulator(c);
    }();
    return simulator;
}

// One sweep: rays, ray casting, noise, dropouts, the scan and the observed surface points.
// Arg: threads (0 = all cores).
void BM_SimHdl64Sweep(benchmark::State& state) {
    const auto threads = static_cast<std::size_t>(state.range(0));
    const tbb::global_control limit(
        tbb::global_control::max_allowed_parallelism,
        threads > 0 ? threads : tbb::this_task_arena::max_concurrency());
    const sim::Simulator& sim = citySimulator();
    sim::Measurement m;  // reused, as simulateSequence does
    std::size_t frame = 0, rays = 0;
    for (auto _ : state) {
        sim.frame(frame, m);
        rays += m.rays.directions.size();
        frame = (frame + 1) % sim.numFrames();
        benchmark::DoNotOptimize(m.scan.points.data());
    }
    state.counters["rays/s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
    state.counters["points"] = double(m.scan.size());
}
BENCHMARK(BM_SimHdl64Sweep)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

// EmbreeScene::intersect alone on the same rays. Arg: threads (0 = all cores).
void BM_SimRayCast(benchmark::State& state) {
    const auto threads = static_cast<std::size_t>(state.range(0));
    const tbb::global_control limit(
        tbb::global_control::max_allowed_parallelism,
        threads > 0 ? threads : tbb::this_task_arena::max_concurrency());
    const sim::Simulator& sim = citySimulator();
    sim::Measurement m;
    sim.frame(0, m);
    std::vector<RayHit> hits;
    for (auto _ : state) {
        sim.staticScene().intersect(m.rays.origins, m.rays.directions, 0.0, 120.0, hits);
        benchmark::DoNotOptimize(hits.data());
    }
    state.counters["rays/s"] = benchmark::Counter(
        double(m.rays.directions.size()) * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimRayCast)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

// The city's triangle mesh and its Embree BVH.
void BM_SimBuildCity(benchmark::State& state) {
    std::size_t triangles = 0;
    for (auto _ : state) {
        const sim::World world = sim::buildCityWorld(sim::CityConfig{}, 1);
        const EmbreeScene scene(world.static_mesh);
        triangles = scene.numTriangles();
    }
    state.counters["triangles"] = double(triangles);
}
BENCHMARK(BM_SimBuildCity)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
