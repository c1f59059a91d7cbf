// Mesh-map benchmarks:
//   BM_PoissonWindow   - Poisson on a PUMA local map (30 simulated city scans, ground-truth
//                        poses, range-image normals up to 50 m) per backend and depth, with the
//                        accuracy of the pruned mesh against the world mesh, so the backends are
//                        compared at equal accuracy.
//   BM_MeshMapPipeline - the odometry with map: {type: mesh}, async: false vs true: per-frame
//                        odometry (registration) ms and map-update ms.
//   BM_MeshWindowFuse  - fusing a local mesh into a global mesh it overlaps.
//   BM_PpmWall         - the PPM paper's wall: plane-fit RMS over 200 ToF frames, ms a frame.
//   lidarmesh bench --benchmark_filter=Poisson

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "fusion/detail/surface_index.hpp"
#include "fusion/mesh_window_fuser.hpp"
#include "maps/detail/window_cloud.hpp"
#include "maps/mesh_map.hpp"
#include "meshing/plane_fit.hpp"
#include "meshing/poisson_mesher.hpp"
#include "meshing/ppm_mesh.hpp"
#include "normals/range_image_normals.hpp"
#include "pipelines/odometry/odometry_pipeline.hpp"
#include "pruning/density_pruners.hpp"
#include "sim/simulator.hpp"
#include "sim/wall_experiment.hpp"

namespace {

using namespace lidarmesh;

struct CityWindow {
    std::vector<Scan> scans;  // sensor frame, with normals
    std::vector<SE3> poses;   // ground truth
    PointCloud cloud;         // all of them in the world frame
    TriangleMesh world;
};

// Frames 0-29 of the default simulated city (HDL-64E), normals as the pipeline computes them.
const CityWindow& cityWindow() {
    static const CityWindow window = [] {
        sim::SimulationConfig c;
        c.frames = 61;
        c.ground_truth.enabled = false;
        const sim::Simulator sim(c);
        const RangeImageNormals normals{RangeImageNormals::Config{}};
        CityWindow w;
        for (std::size_t i = 0; i < 60; ++i) {
            Scan s = sim.frame(i).scan;
            normals.compute(s);
            w.poses.push_back(sim.sensorPose(sim.frameTime(i)));
            w.scans.push_back(std::move(s));
        }
        for (std::size_t k = 0; k < 30; ++k) {
            for (std::size_t i = 0; i < w.scans[k].size(); ++i) {
                if (w.scans[k].normals[i].squaredNorm() == 0.0) continue;
                w.cloud.points.push_back(w.poses[k] * w.scans[k].points[i]);
                w.cloud.normals.push_back(w.poses[k].rotation() * w.scans[k].normals[i]);
            }
        }
        w.world = sim.world().static_mesh;
        return w;
    }();
    return window;
}

// Fraction of the mesh's surface (one sample per 0.2 m x 0.2 m) within 5 cm of `reference`.
double fractionWithin5cm(const TriangleMesh& mesh, const TriangleMesh& reference) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<Eigen::Vector3d> samples;
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d a = mesh.vertices[t[0]], b = mesh.vertices[t[1]],
                              c = mesh.vertices[t[2]];
        const double expected = 0.5 * (b - a).cross(c - a).norm() / 0.04;
        int n = static_cast<int>(expected) + (u01(rng) < expected - static_cast<int>(expected));
        for (int k = 0; k < n; ++k) {
            double r1 = u01(rng), r2 = u01(rng);
            if (r1 + r2 > 1.0) r1 = 1.0 - r1, r2 = 1.0 - r2;
            samples.push_back(a + r1 * (b - a) + r2 * (c - a));
        }
    }
    if (samples.empty()) return 0.0;
    Eigen::Vector3d lo = samples.front(), hi = lo;
    for (const auto& p : samples) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    lo.array() -= 0.05;
    hi.array() += 0.05;
    std::vector<int> ids;
    for (std::size_t i = 0; i < reference.triangles.size(); ++i) {
        const auto& t = reference.triangles[i];
        const Eigen::Vector3d tlo = reference.vertices[t[0]]
                                        .cwiseMin(reference.vertices[t[1]])
                                        .cwiseMin(reference.vertices[t[2]]);
        const Eigen::Vector3d thi = reference.vertices[t[0]]
                                        .cwiseMax(reference.vertices[t[1]])
                                        .cwiseMax(reference.vertices[t[2]]);
        if ((tlo.array() <= hi.array()).all() && (thi.array() >= lo.array()).all()) {
            ids.push_back(static_cast<int>(i));
        }
    }
    const fusion_detail::SurfaceIndex index(reference, ids, 0.05, lo, hi);
    std::size_t near = 0;
    for (const auto& p : samples) {
        bool found = false;
        index.forEachNear(p, [&](int) { found = true; });
        near += found;
    }
    return static_cast<double>(near) / static_cast<double>(samples.size());
}

// Args: variant (0 = open3d, 1 = pcl, 2 = open3d with density support), depth, threads (0 = all
// cores), max_distance [cm], voxel [cm] (the map's downsampling of the window, timed with the
// meshing).
void BM_PoissonWindow(benchmark::State& state) {
    const CityWindow& w = cityWindow();
    const double voxel = 0.01 * static_cast<double>(state.range(4));
    maps_detail::WindowSnapshot snapshot;
    for (std::size_t k = 0; k < 30; ++k) {
        snapshot.push_back(maps_detail::WindowScan::from(w.scans[k], w.poses[k], true, voxel));
    }
    PoissonMesher::Config c;
    c.backend = state.range(0) == 1 ? "pcl" : "open3d";
    c.density = state.range(0) == 0 ? "octree" : "support";
    c.depth = static_cast<int>(state.range(1));
    c.threads = static_cast<int>(state.range(2));
    c.max_distance = 0.01 * static_cast<double>(state.range(3));
    const PoissonMesher mesher(c);
    TriangleMesh mesh;
    std::size_t points = w.cloud.size();
    for (auto _ : state) {
        if (voxel > 0.0) {
            const PointCloud cloud = maps_detail::windowCloud(snapshot, voxel);
            points = cloud.size();
            mesh = mesher.reconstruct(cloud);
        } else {
            mesh = mesher.reconstruct(w.cloud);
        }
        benchmark::DoNotOptimize(mesh.vertices.data());
    }
    DensityQuantilePruner(DensityQuantilePruner::Config{}).prune(mesh);
    state.SetLabel(c.backend + " " + c.density);
    state.counters["points"] = double(points);
    state.counters["vertices"] = double(mesh.vertices.size());
    state.counters["MB"] = double(mesh.memoryBytes()) / 1e6;
    state.counters["within_5cm"] = fractionWithin5cm(mesh, w.world);
}
BENCHMARK(BM_PoissonWindow)
    ->ArgNames({"variant", "depth", "threads", "trim_cm", "voxel_cm"})
    ->Args({0, 9, 1, 0, 0})
    ->Args({1, 9, 1, 0, 0})
    ->Args({0, 10, 1, 0, 0})
    ->Args({1, 10, 1, 0, 0})
    ->Args({0, 10, 0, 0, 0})
    ->Args({1, 10, 0, 0, 0})
    ->Args({0, 10, 1, 100, 0})
    ->Args({1, 10, 1, 100, 0})
    ->Args({2, 10, 1, 100, 0})
    ->Args({0, 10, 1, 30, 0})
    ->Args({1, 10, 1, 30, 0})
    ->Args({0, 10, 1, 100, 10})
    ->Args({1, 10, 1, 100, 10})
    ->Args({2, 10, 1, 100, 10})
    ->Args({0, 10, 1, 100, 5})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The odometry on 60 simulated frames with configs/puma.yaml's mesh map at Poisson depth 9
// (window 30 in 10 cm voxels, pcl::Poisson, support density, 10 % pruning, 1 m trim, fused
// every 30). Arg: async (0 / 1). Per-frame registration and map ms (the map
// stage's time in the frame), and the mean time of one local mesh (mesh + prune; with async it
// runs in the background while frames go on).
void BM_MeshMapPipeline(benchmark::State& state) {
    const CityWindow& w = cityWindow();
    const bool async = state.range(0) != 0;
    const std::string yaml = std::string(R"(
normals: {type: range_image}
registration:
  association: {type: ray_cast, max_distance: 1.0}
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
bootstrap: {scans: 30, association: {type: point_map}}
map:
  type: mesh
  window: 30
  remesh_every: 1
  voxel: 0.1
  mesher: {type: poisson, backend: pcl, density: support, depth: 9, threads: 1, max_distance: 1.0}
  pruner: {type: density_quantile, quantile: 0.1}
  fuser: {type: mesh_window, every: 30}
  async: )") + (async ? "true" : "false") +
                             "\n";
    double registration = 0.0, map = 0.0, total = 0.0, mesh_update = 0.0;
    std::size_t frames = 0, meshes = 0, updates_seen = 0;
    for (auto _ : state) {
        OdometryPipeline pipeline(PipelineConfig::fromYaml(ConfigNode::parse(yaml, "bench.yaml")));
        std::size_t meshes_seen = 0;
        for (const Scan& s : w.scans) {
            Scan raw = s;
            raw.normals.clear();
            const FrameResult r = pipeline.processFrame(raw);
            registration += r.timings.get("registration");
            map += r.timings.get("map");
            total += r.timings.total();
            ++frames;
            // Each new local mesh's mesh + prune time (the background job's, when async).
            double count = 0.0, seconds = 0.0;
            for (const auto& [name, value] : pipeline.map().statistics()) {
                if (name == "local_meshes") count = value;
                if (name == "mesh_update_s") seconds = value;
            }
            if (count > double(meshes_seen)) {
                meshes_seen = std::size_t(count);
                mesh_update += seconds;
                ++updates_seen;
            }
        }
        pipeline.map().finish();
        meshes += dynamic_cast<MeshMap&>(pipeline.map()).localMeshCount();
    }
    const double n = double(std::max<std::size_t>(frames, 1));
    state.SetLabel(async ? "async" : "sync");
    state.counters["registration_ms"] = 1e3 * registration / n;
    state.counters["map_ms"] = 1e3 * map / n;
    state.counters["frame_ms"] = 1e3 * total / n;
    state.counters["local_meshes"] = double(meshes) / double(state.iterations());
    state.counters["mesh_update_ms"] =
        1e3 * mesh_update / double(std::max<std::size_t>(updates_seen, 1));
}
BENCHMARK(BM_MeshMapPipeline)
    ->ArgName("async")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Fusing the mesh of frames 30-59 into the global mesh of frames 0-29 (they overlap for tens
// of metres). Arg: merge (0 = nearest_view, 1 = none).
void BM_MeshWindowFuse(benchmark::State& state) {
    const CityWindow& w = cityWindow();
    static const std::pair<TriangleMesh, TriangleMesh> windows = [&] {
        PoissonMesher::Config c;
        c.depth = 9;
        const PoissonMesher mesher(c);
        const DensityQuantilePruner pruner{DensityQuantilePruner::Config{}};
        std::pair<TriangleMesh, TriangleMesh> out;
        for (std::size_t half = 0; half < 2; ++half) {
            maps_detail::WindowSnapshot snapshot;
            for (std::size_t k = 30 * half; k < 30 * half + 30; ++k) {
                snapshot.push_back(
                    maps_detail::WindowScan::from(w.scans[k], w.poses[k], true, 0.0));
            }
            TriangleMesh m = mesher.reconstruct(maps_detail::windowCloud(snapshot, 0.0));
            pruner.prune(m);
            m.vertex_attributes["view_distance"] = maps_detail::viewDistances(m.vertices, snapshot);
            (half == 0 ? out.first : out.second) = std::move(m);
        }
        return out;
    }();
    MeshWindowFuser::Config c;
    c.merge = state.range(0) == 0 ? "nearest_view" : "none";
    const MeshWindowFuser fuser(c);
    TriangleMesh global;
    for (auto _ : state) {
        state.PauseTiming();
        global = windows.first;
        state.ResumeTiming();
        fuser.fuse(global, windows.second);
    }
    state.SetLabel(c.merge);
    state.counters["triangles_in"] =
        double(windows.first.triangles.size() + windows.second.triangles.size());
    state.counters["triangles_out"] = double(global.triangles.size());
}
BENCHMARK(BM_MeshWindowFuse)
    ->ArgName("none")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The PPM paper's experiment (Cahier et al. 2011, Fig. 3): 200 frames of a static ToF camera
// 1.3 m from a wall. Plane fit (RMS, correlation) of the PPM's vertices after 10, 50 and 200
// frames, against raw per-frame triangulation of the last frame; ms per frame of
// PpmMesh::integrate. (`lidarmesh run` with a ppm map writes the whole curve to map_stats.csv.)
void BM_PpmWall(benchmark::State& state) {
    const sim::Simulator sim(sim::wallExperiment(200));
    const SE3 pose = sim.sensorPose(0.0);
    const Eigen::Vector3d origin = pose.translation();
    std::vector<Scan> frames;
    for (std::size_t i = 0; i < 200; ++i) frames.push_back(sim.frame(i).scan);
    std::vector<PlaneFit> fits;
    PlaneFit raw;
    for (auto _ : state) {
        PpmMesh ppm{PpmMesh::Config{}};
        fits.clear();
        for (const Scan& f : frames) {
            ppm.integrate(f, pose);
            state.PauseTiming();
            fits.push_back(fitPlane(ppm.mesh().vertices, origin));
            state.ResumeTiming();
        }
        state.PauseTiming();
        PpmMesh single{PpmMesh::Config{}};
        single.integrate(frames.back(), pose);
        raw = fitPlane(single.mesh().vertices, origin);
        state.ResumeTiming();
    }
    state.counters["ms_per_frame"] =
        benchmark::Counter(200.0 * double(state.iterations()),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["raw_rms_mm"] = 1e3 * raw.rms;
    state.counters["raw_r"] = raw.correlation;
    for (const std::size_t n : {10, 50, 200}) {
        state.counters["ppm_rms_mm@" + std::to_string(n)] = 1e3 * fits[n - 1].rms;
        state.counters["ppm_r@" + std::to_string(n)] = fits[n - 1].correlation;
    }
}
BENCHMARK(BM_PpmWall)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
