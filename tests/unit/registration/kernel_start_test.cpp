// registration.solver.kernel_start: a scan 0.8 m off along a corridor, as from a standing start.
// Started at 8 x 0.1 m and halved to its own scale, Geman-McClure lands within a millimetre, in
// fewer iterations than the narrow kernel alone, and converges only once the kernel is its own
// (0.8, 0.4, 0.2, 0.1 m: at least four iterations). (On a real standing start, the second frame of
// configs/sim/city_hard.yaml at 10 m/s, the narrow kernel alone ended at the cap 0.30 m off,
// started wide 0.02 m: that drive is tests/integration/hard_drive_odometry_test.cpp; this clean
// room converges either way.)

#include <catch2/catch.hpp>

#include <random>

#include "association/point_map_association.hpp"
#include "registration/gauss_newton.hpp"
#include "registration/kernel.hpp"
#include "registration/metric.hpp"
#include "unit/registration/room_scan.hpp"

using namespace lidarmesh;

TEST_CASE("kernel_start: a narrow kernel started wide lands from 0.8 m off",
          "[registration][kernel]") {
    std::mt19937 rng(7);
    const PointCloud target = test::roomScan(rng, 2000);
    const PointCloud source = test::roomScan(rng, 2000);
    PointMapAssociation::Config gate;
    gate.max_distance = 1.0;
    PointMapAssociation association(gate);
    association.setTarget(RegistrationTarget::ofPoints(std::make_shared<PointCloud>(target), 1));
    const auto metric = metricRegistry().create(ConfigNode::parse("type: plane_to_plane"));
    const auto kernel =
        kernelRegistry().create(ConfigNode::parse("{type: geman_mcclure, scale: 0.1}"));
    Vector6d xi;
    xi << 0.8, 0.0, 0.0, 0.0, 0.0, 0.0;  // along the corridor
    const SE3 initial = SE3::exp(xi);

    SolverConfig narrow;
    narrow.max_iterations = 15;
    narrow.convergence = 1e-3;
    SolverConfig annealed = narrow;
    annealed.kernel_start = 8.0;
    const RegistrationResult a =
        registerScan(source.points, source.normals, Eigen::Vector3d::Zero(), initial,
                     {association, *metric, *kernel}, narrow);
    const RegistrationResult b =
        registerScan(source.points, source.normals, Eigen::Vector3d::Zero(), initial,
                     {association, *metric, *kernel}, annealed);
    const double off_a = a.pose.translation().norm(), off_b = b.pose.translation().norm();
    INFO("narrow: " << off_a << " m after " << a.iterations
                    << " iterations; started wide: " << off_b << " m after " << b.iterations);
    CHECK(off_b < 0.001);
    CHECK(b.converged);
    CHECK(b.iterations >= 4);
    CHECK(b.iterations < a.iterations);
}
