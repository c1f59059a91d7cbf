// Baseline-map benchmarks: integration cost per scan of the maps of PUMA's Table I / Fig. 4
// comparison, on 50 simulated city scans (HDL-64E, ground-truth poses, range-image normals,
// the scan cropped to [2, 100] m as the pipeline does), each map built from its YAML:
//   BM_BaselineMap/map:0   map: {type: points} (0.5 m voxels, 20 a voxel, 100 m crop)
//   BM_BaselineMap/map:1   map: {type: tsdf}, integration only (remesh_every: 1000)
//   BM_BaselineMap/map:2   map: {type: tsdf}, target mesh of the 100 m cube around the sensor
//                          re-extracted after every scan (target_range: 50)
//   BM_BaselineMap/map:3   map: {type: tsdf}, target mesh of the whole field after every scan
//   BM_BaselineMap/map:4   map: {type: surfel}
// Counters: ms_per_scan (integrate, target included), MB after the last scan, and the map's
// size (points, active voxels, surfels).
//   lidarmesh bench --benchmark_filter=BaselineMap

#include <benchmark/benchmark.h>

#include <chrono>

#include "core/scan_filters.hpp"
#include "maps/surfel_map.hpp"
#include "maps/tsdf_map.hpp"
#include "normals/range_image_normals.hpp"
#include "sim/simulator.hpp"

namespace {

using namespace lidarmesh;

constexpr std::size_t kScans = 50;

struct CityScans {
    std::vector<Scan> scans;  // sensor frame, with normals
    std::vector<SE3> poses;   // ground truth
};

const CityScans& cityScans() {
    static const CityScans data = [] {
        sim::SimulationConfig c;
        c.frames = kScans + 1;
        c.ground_truth.enabled = false;
        const sim::Simulator sim(c);
        const RangeImageNormals normals{RangeImageNormals::Config{}};
        CityScans d;
        for (std::size_t i = 0; i < kScans; ++i) {
            Scan s = cropRange(sim.frame(i).scan, 2.0, 100.0);
            normals.compute(s);
            d.poses.push_back(sim.sensorPose(sim.frameTime(i)));
            d.scans.push_back(std::move(s));
        }
        return d;
    }();
    return data;
}

const char* const kMaps[] = {
    "type: points\nvoxel_size: 0.5\nmax_points_per_voxel: 20\nmax_range: 100.0\n",
    "type: tsdf\nremesh_every: 1000\n",
    "type: tsdf\ntarget_range: 50.0\n",
    "type: tsdf\n",
    "type: surfel\n",
};

void BM_BaselineMap(benchmark::State& state) {
    const CityScans& d = cityScans();
    const char* yaml = kMaps[state.range(0)];
    double seconds = 0.0;
    std::size_t bytes = 0, size = 0;
    for (auto _ : state) {
        auto map = mapRegistry().create(ConfigNode::parse(yaml, "bench.yaml"));
        const auto start = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < d.scans.size(); ++i) map->integrate(d.scans[i], d.poses[i]);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        bytes = map->memoryBytes();
        if (auto* tsdf = dynamic_cast<TsdfMap*>(map.get())) {
            size = tsdf->activeVoxels();
        } else if (auto* surfels = dynamic_cast<SurfelMap*>(map.get())) {
            size = surfels->size();
        } else {
            size = map->target().points->size();
        }
    }
    const double scans = double(state.iterations()) * double(d.scans.size());
    state.counters["ms_per_scan"] = 1e3 * seconds / scans;
    state.counters["MB"] = double(bytes) / 1e6;
    state.counters["elements"] = double(size);
}
BENCHMARK(BM_BaselineMap)
    ->ArgName("map")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Arg(4)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
