// Odometry stage benchmarks on a simulated city scan (HDL-64E, ~120k points):
//   BM_OdometryNormals/<type>     - normals of one full scan (target: <= 10 ms, range_image)
//   BM_OdometryRayCastAssociation - one ray per point onto a dense local mesh (>= 5 M rays/s)
//   BM_OdometryRegistration/<src> - all ICP iterations of one scan from the constant-velocity
//                                   prediction (<= 50 ms): frame-to-mesh (PUMA) on the vertex
//                                   map (puma.yaml), the full scan and a 0.25 m voxel source
//   lidarmesh bench odometry      - these, then the whole pipeline over a sequence
#include <benchmark/benchmark.h>

#include <memory>

#include "association/ray_cast_association.hpp"
#include "core/scan_filters.hpp"
#include "normals/normal_estimator.hpp"
#include "normals/range_image_normals.hpp"
#include "registration/gauss_newton.hpp"
#include "registration/kernels/robust_kernels.hpp"
#include "registration/metrics/point_to_plane.hpp"
#include "sim/local_surface.hpp"
#include "sim/simulator.hpp"

namespace {

using namespace lidarmesh;

struct CityScans {
    std::vector<Scan> scans;  // frames 10 and 11, sensor frame, cropped as puma.yaml
    std::vector<SE3> poses;   // ground truth of frames 9, 10, 11
    std::shared_ptr<TriangleMesh> local;
};

const CityScans& cityScans() {
    static const CityScans city = [] {
        sim::SimulationConfig c;
        c.frames = 12;
        c.ground_truth.enabled = false;
        const sim::Simulator sim(c);
        CityScans s;
        for (std::size_t i = 9; i <= 11; ++i) s.poses.push_back(sim.sensorPose(sim.frameTime(i)));
        for (std::size_t i = 10; i <= 11; ++i)
            s.scans.push_back(cropRange(sim.frame(i).scan, 2.0, 100.0));
        s.local = std::make_shared<TriangleMesh>(
            sim::localSurface(sim.world().static_mesh, s.poses[1].translation(), 50.0, 0.3));
        return s;
    }();
    return city;
}

void BM_OdometryNormals(benchmark::State& state, const char* type) {
    const auto normals = normalsRegistry().create(ConfigNode::parse(std::string("type: ") + type));
    const Scan& input = cityScans().scans[0];
    Scan scan;
    for (auto _ : state) {
        state.PauseTiming();
        scan = input;
        state.ResumeTiming();
        normals->compute(scan);
        benchmark::DoNotOptimize(scan.normals.data());
    }
    state.counters["points"] = double(input.size());
}
BENCHMARK_CAPTURE(BM_OdometryNormals, range_image, "range_image")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_OdometryNormals, pca, "pca")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OdometryRayCastAssociation(benchmark::State& state) {
    const CityScans& city = cityScans();
    RayCastAssociation association(RayCastAssociation::Config{});
    association.setTarget(RegistrationTarget::ofMesh(city.local, 1));
    const Scan& scan = city.scans[0];
    std::vector<Eigen::Vector3d> world(scan.size());
    for (std::size_t i = 0; i < scan.size(); ++i) world[i] = city.poses[1] * scan.points[i];
    Correspondences pairs;
    for (auto _ : state) {
        association.associate(world, city.poses[1].translation(), pairs);
        benchmark::DoNotOptimize(pairs.source.data());
    }
    state.counters["rays/s"] =
        benchmark::Counter(double(world.size()), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["hit %"] = 100.0 * double(pairs.size()) / double(world.size());
    state.counters["triangles"] = double(city.local->triangles.size());
}
BENCHMARK(BM_OdometryRayCastAssociation)->Unit(benchmark::kMillisecond)->UseRealTime();

// Frame 11 against the local mesh, from the constant-velocity prediction of frames 9 and 10,
// with the source as puma.yaml gives it (the range image's vertex map: one point per pixel
// within 50 m), the whole scan, or a 0.25 m voxel grid of it.
enum class Source { VertexMap, FullScan, Voxel25cm };

Scan registrationSource(const Scan& scan, Source kind) {
    switch (kind) {
        case Source::VertexMap: {
            RangeImageNormals::Config c;
            c.vertex_map = "scan";
            Scan s = scan;
            RangeImageNormals(c).compute(s);
            return s;
        }
        case Source::FullScan:
            return scan;
        case Source::Voxel25cm:
            return voxelDownsample(scan, 0.25);
    }
    return scan;
}

void BM_OdometryRegistration(benchmark::State& state, Source kind) {
    const CityScans& city = cityScans();
    RayCastAssociation association(RayCastAssociation::Config{});
    association.setTarget(RegistrationTarget::ofMesh(city.local, 1));
    const PointToPlane metric(PointToPlane::Config{});
    const HuberKernel kernel(KernelScaleConfig{});
    const Scan source = registrationSource(city.scans[1], kind);
    const SE3 prediction = city.poses[1] * (city.poses[0].inverse() * city.poses[1]);
    RegistrationResult r;
    for (auto _ : state) {
        r = registerScan(source.points, {}, source.origin, prediction,
                         {association, metric, kernel}, SolverConfig{});
        benchmark::DoNotOptimize(r.pose);
    }
    const SE3 err = cityScans().poses[2].inverse() * r.pose;
    state.counters["iterations"] = r.iterations;
    state.counters["points"] = double(source.size());
    state.counters["err cm"] = 100.0 * err.translation().norm();
}
BENCHMARK_CAPTURE(BM_OdometryRegistration, vertex_map, Source::VertexMap)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_OdometryRegistration, full_scan, Source::FullScan)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_OdometryRegistration, voxel_25cm, Source::Voxel25cm)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
