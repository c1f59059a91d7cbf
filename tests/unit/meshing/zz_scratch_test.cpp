// Scratch timings (hidden; to be removed).
#include <chrono>
#include <iostream>
#include <catch2/catch.hpp>
#include "maps/detail/window_cloud.hpp"
#include "meshing/poisson_mesher.hpp"
#include "pruning/density_pruners.hpp"
#include "unit/meshing/mesh_test_support.hpp"
using namespace lidarmesh;
namespace {
double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}
TEST_CASE("scratch wall poisson", "[.scratch]") {
    PointCloud cloud;
    for (int i = 0; i < 3; ++i) {
        const double sp = getenv("SPACING") ? atof(getenv("SPACING")) : 0.05;
        const double range = getenv("RANGE") ? atof(getenv("RANGE")) : 8.0;
        Scan s = test::wallScan({-4.0, double(i), 1.5}, 0.0, -10, 30, 3, range, sp, 0.005, i + 1);
        cloud.points.insert(cloud.points.end(), s.points.begin(), s.points.end());
        cloud.normals.insert(cloud.normals.end(), s.normals.begin(), s.normals.end());
    }
    std::cout << cloud.size() << " points\n";
    for (std::string backend : {"open3d", "pcl"}) {
        for (int depth : {7, 8, 7, 8, 6}) {
            PoissonMesher::Config c;
            c.backend = backend;
            c.depth = depth;
            c.threads = 1;
            auto t0 = std::chrono::steady_clock::now();
            auto m = PoissonMesher(c).reconstruct(cloud);
            std::cout << backend << " depth " << depth << ": " << since(t0) << " s, " << m.vertices.size() << " vertices\n";
        }
    }
}
TEST_CASE("scratch city poisson", "[.scratch]") {
    auto t0 = std::chrono::steady_clock::now();
    auto s = test::cityScans(5, 2);
    std::cout << "sim " << since(t0) << " s\n";
    const PointCloud cloud = test::worldCloud(s);
    std::cout << cloud.size() << " points\n";
    for (std::string backend : {"open3d", "pcl"}) {
        for (int depth : {8, 9}) {
            PoissonMesher::Config c;
            c.backend = backend;
            c.depth = depth;
            t0 = std::chrono::steady_clock::now();
            auto m = PoissonMesher(c).reconstruct(cloud);
            std::cout << backend << " depth " << depth << ": " << since(t0) << " s, " << m.vertices.size() << " vertices\n";
        }
    }
}
TEST_CASE("scratch determinism", "[.scratch2]") {
    PointCloud cloud;
    for (int i = 0; i < 3; ++i) {
        const double sp = getenv("SPACING") ? atof(getenv("SPACING")) : 0.05;
        const double range = getenv("RANGE") ? atof(getenv("RANGE")) : 8.0;
        Scan s = test::wallScan({-4.0, double(i), 1.5}, 0.0, -10, 30, 3, range, sp, 0.005, i + 1);
        cloud.points.insert(cloud.points.end(), s.points.begin(), s.points.end());
        cloud.normals.insert(cloud.normals.end(), s.normals.begin(), s.normals.end());
    }
    for (std::string backend : {"open3d", "pcl"}) {
        for (int threads : {1, 2}) {
            PoissonMesher::Config c;
            c.backend = backend;
            c.depth = 8;
            c.threads = threads;
            for (int rep = 0; rep < 3; ++rep) {
                auto t0 = std::chrono::steady_clock::now();
                auto m = PoissonMesher(c).reconstruct(cloud);
                double sum = 0; for (auto& v : m.vertices) sum += v.sum();
                std::cout << backend << " threads " << threads << ": " << since(t0) << " s, " << m.vertices.size() << " vertices " << m.triangles.size() << " sum " << sum << "\n";
            }
        }
    }
}
TEST_CASE("scratch city threads", "[.scratch3]") {
    auto s = test::cityScans(5, 2);
    const PointCloud cloud = test::worldCloud(s);
    for (std::string backend : {"open3d", "pcl"}) {
        for (int threads : {1, 2}) {
            PoissonMesher::Config c;
            c.backend = backend;
            c.depth = 9;
            c.threads = threads;
            for (int rep = 0; rep < 2; ++rep) {
                auto t0 = std::chrono::steady_clock::now();
                auto m = PoissonMesher(c).reconstruct(cloud);
                std::cout << backend << " threads " << threads << ": " << since(t0) << " s, " << m.vertices.size() << " vertices " << m.triangles.size() << "\n";
            }
        }
    }
}
TEST_CASE("scratch city accuracy", "[.scratch4]") {
    auto s = test::cityScans(getenv("NSCANS") ? atoi(getenv("NSCANS")) : 5, 2, 0, getenv("RANGE") ? atof(getenv("RANGE")) : 25.0);
    const PointCloud cloud = test::worldCloud(s);
    std::vector<Eigen::Vector3d> every_20th;
    for (std::size_t i = 0; i < cloud.size(); i += 20) every_20th.push_back(cloud.points[i]);
    int depth = getenv("DEPTH") ? atoi(getenv("DEPTH")) : 9;
    for (std::string backend : {"open3d", "pcl"}) {
        for (double maxd : {0.0, 0.2, 0.3}) {
            PoissonMesher::Config c;
            c.backend = backend;
            c.depth = depth;
            c.threads = 1;
            c.max_distance = maxd;
            auto t0 = std::chrono::steady_clock::now();
            const auto full = PoissonMesher(c).reconstruct(cloud);
            double tp = since(t0);
            for (double q : {0.1}) {
                auto m = full;
                DensityQuantilePruner::Config pc; pc.quantile = q;
                DensityQuantilePruner(pc).prune(m);
                t0 = std::chrono::steady_clock::now();
                const auto samples = test::sampleSurface(m, 0.1);
                const auto d = test::distancesToMesh(samples, s.world, 0.25);
                const double cov = test::fractionBelow(test::distancesToMesh(every_20th, m, 0.25), 0.1);
                std::cout << backend << " depth " << depth << " maxd " << maxd << " q " << q << ": poisson " << tp << " s, eval " << since(t0) << " s, "
                          << m.vertices.size() << " v; <5cm " << test::fractionBelow(d, 0.05) << " <10cm " << test::fractionBelow(d, 0.1)
                          << " <20cm " << test::fractionBelow(d, 0.2) << " mean(capped) " << [&]{double a=0; for(double x:d) a+=x; return a/d.size();}() << " coverage10 " << cov << "\n";
            }
        }
    }
}
#include <Eigen/Eigenvalues>
#include "meshing/ppm_mesh.hpp"
#include "sim/simulator.hpp"
TEST_CASE("scratch ppm", "[.scratch5]") {
    sim::SimulationConfig c;
    c.world = "wall"; c.sensor = "tof"; c.frames = 60; c.ground_truth.enabled = false;
    if (getenv("TILT")) c.wall.tilt = atof(getenv("TILT"));
    const sim::Simulator simulator(c);
    const SE3 pose = simulator.sensorPose(0.0);
    PpmMesh::Config pc;
    if (getenv("RHO")) pc.angular_resolution = atof(getenv("RHO"));
    PpmMesh ppm(pc);
    // plane from world: fit on all vertices; report residual stats per gamma bucket
    for (int i = 0; i < 60; ++i) {
        const Scan scan = simulator.frame(i).scan;
        ppm.integrate(scan, pose);
        const auto& m = ppm.mesh();
        const auto& g = m.vertex_attributes.at("observations");
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (auto& p : m.vertices) mean += p;
        mean /= m.vertices.size();
        Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
        for (auto& p : m.vertices) cov += (p - mean) * (p - mean).transpose();
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
        Eigen::Vector3d n = es.eigenvectors().col(0);
        double s_hi = 0, s_lo = 0; int n_hi = 0, n_lo = 0; double gsum = 0;
        for (std::size_t k = 0; k < m.vertices.size(); ++k) {
            double r = (m.vertices[k] - mean).dot(n);
            gsum += g[k];
            if (g[k] > 0.5 * (i + 1)) { s_hi += r * r; ++n_hi; } else { s_lo += r * r; ++n_lo; }
        }
        if (i % 5 == 0 || i == 59)
            std::cout << "frame " << i << " v " << m.vertices.size() << " t " << m.triangles.size() << " obs " << ppm.lastFrame().observed << "/" << ppm.lastFrame().pixels << " occl " << ppm.lastFrame().occluded << " new_t " << ppm.lastFrame().new_triangles
                      << " rms_all " << 1e3*std::sqrt(es.eigenvalues()[0] / m.vertices.size()) << " rms_hi " << 1e3*std::sqrt(s_hi / std::max(n_hi,1)) << " (" << n_hi << ") rms_lo " << 1e3*std::sqrt(s_lo / std::max(n_lo,1)) << " (" << n_lo << ") mean_gamma " << gsum / m.vertices.size() << " rho " << ppm.lastFrame().rho_deg << "\n";
    }
}
#include "pipelines/odometry_pipeline.hpp"
TEST_CASE("scratch ppm odometry", "[.scratch6]") {
    const int n = getenv("NFRAMES") ? atoi(getenv("NFRAMES")) : 20;
    auto s = test::cityScans(n, 1, 0, 100.0);
    const std::string cfg = getenv("CFG") ? getenv("CFG") : "/work/main/configs/ablations/ppm_map.yaml";
    OdometryPipeline pipeline(PipelineConfig::load(cfg));
    const SE3 first = s.poses[0];
    for (int i = 0; i < n; ++i) {
        Scan raw = s.scans[i];
        raw.normals.clear();
        auto t0 = std::chrono::steady_clock::now();
        const FrameResult r = pipeline.processFrame(raw);
        const SE3 gt = first.inverse() * s.poses[i];
        std::cout << "frame " << i << " " << toString(r.status) << " corr " << r.correspondences << " it " << r.iterations
                  << " err " << 100 * (r.pose.translation() - gt.translation()).norm() << " cm, " << since(t0) << " s"
                  << " reg " << r.timings.get("registration") << " map " << r.timings.get("map") << " mem " << pipeline.map().memoryBytes() / 1e6 << " MB\n";
    }
}
