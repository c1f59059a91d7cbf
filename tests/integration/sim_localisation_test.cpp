// Localisation against a known mesh (the simulator's world): ray-cast association +
// point-to-plane + Huber must put every frame of a 50-frame city sequence within 2 cm and
// 0.05 deg of the ground truth, starting each frame from the constant-velocity prediction.

#include <catch2/catch.hpp>

#include "association/ray_cast_association.hpp"
#include "registration/gauss_newton.hpp"
#include "registration/kernels/robust_kernels.hpp"
#include "registration/metrics/point_to_plane.hpp"
#include "sim/simulator.hpp"

using namespace lidarmesh;

TEST_CASE("Localisation on the simulated city mesh: every frame within 2 cm, 0.05 deg",
          "[integration][sim][localisation]") {
    sim::SimulationConfig config;
    config.world = "city";
    config.sensor = "hdl64";
    config.frames = 50;
    config.seed = 3;
    const sim::Simulator sim(config);

    auto mesh = std::make_shared<TriangleMesh>(sim.world().static_mesh);
    mesh->computeTriangleNormals();
    RayCastAssociation association(RayCastAssociation::Config{});
    association.setTarget(RegistrationTarget::ofMesh(mesh, 1));
    const PointToPlane metric(PointToPlane::Config{});
    const HuberKernel kernel(KernelScaleConfig{});

    std::vector<SE3> estimates;
    double worst_t = 0.0, worst_r = 0.0;
    for (std::size_t i = 0; i < sim.numFrames(); ++i) {
        const SE3 truth = sim.sensorPose(sim.frameTime(i));
        SE3 initial;
        if (estimates.empty()) {
            Vector6d offset;
            offset << 0.3, -0.2, 0.05, 0.01, -0.01, 0.03;  // 0.37 m, 2 deg off, sensor frame
            initial = truth * SE3::exp(offset);
        } else if (estimates.size() == 1) {
            initial = estimates.back();
        } else {
            const SE3& a = estimates[estimates.size() - 2];
            const SE3& b = estimates.back();
            initial = b * (a.inverse() * b);
        }
        const Scan scan = sim.frame(i).scan;
        const RegistrationResult r = registerScan(scan.points, {}, scan.origin, initial,
                                                  {association, metric, kernel}, SolverConfig{});
        const SE3 err = truth.inverse() * r.pose;
        INFO("frame " << i << ": " << err.translation().norm() << " m, "
                      << err.angle() * 180 / M_PI << " deg, " << r.correspondences << " pairs");
        CHECK(err.translation().norm() < 0.02);
        CHECK(err.angle() * 180.0 / M_PI < 0.05);
        worst_t = std::max(worst_t, err.translation().norm());
        worst_r = std::max(worst_r, err.angle() * 180.0 / M_PI);
        estimates.push_back(r.pose);
    }
    WARN("localisation on the world mesh: worst frame " << worst_t * 100 << " cm, " << worst_r
                                                        << " deg");
}
