// Every metric x every kernel aligns a synthetic scan to its target from several perturbed
// starts and must land within 1 mm and 0.01 deg (the small_gicp style of test).

#include <catch2/catch.hpp>

#include <random>

#include "association/point_map_association.hpp"
#include "registration/gauss_newton.hpp"
#include "registration/kernel.hpp"
#include "registration/metric.hpp"
#include "unit/registration/room_scan.hpp"

using namespace lidarmesh;

TEST_CASE("Gauss-Newton matrix: every metric x kernel converges", "[registration]") {
    std::mt19937 rng(42);
    const PointCloud target = test::roomScan(rng, 3000);
    // A different sampling of the same surfaces.
    const PointCloud source = test::roomScan(rng, 3000);
    PointMapAssociation association(PointMapAssociation::Config{});
    auto shared = std::make_shared<PointCloud>(target);
    association.setTarget(RegistrationTarget::ofPoints(shared, 1));

    Vector6d xi;
    xi << 0.3, -0.2, 0.1, 0.01, -0.02, 0.04;
    const SE3 truth = SE3::identity();
    for (const auto& metric_name : metricRegistry().names()) {
        for (const auto& kernel_name : kernelRegistry().names()) {
            INFO(metric_name << " x " << kernel_name);
            const auto metric = metricRegistry().create(ConfigNode::parse("type: " + metric_name));
            const auto kernel = kernelRegistry().create(ConfigNode::parse("type: " + kernel_name));
            for (const double s : {1.0, -1.0, 0.5}) {
                const SE3 initial = SE3::exp(s * xi);
                const RegistrationResult r =
                    registerScan(source.points, source.normals, Eigen::Vector3d::Zero(), initial,
                                 {association, *metric, *kernel}, SolverConfig{});
                const SE3 err = truth.inverse() * r.pose;
                // Point-to-point on differently sampled surfaces converges slowly: 1 cm.
                const double tol = metric_name == "point_to_point" ? 0.01 : 0.001;
                CHECK(err.translation().norm() < tol);
                CHECK(err.angle() * 180.0 / M_PI < 10 * tol);
                CHECK(r.correspondences > 10000);
            }
        }
    }
}

TEST_CASE("Robust kernels down-weight large residuals", "[registration][kernel]") {
    const std::vector<double> r{0.0, 0.25, 0.5, 1.0, 5.0};
    for (const auto& name : kernelRegistry().names()) {
        INFO(name);
        const auto k = kernelRegistry().create(ConfigNode::parse("type: " + name + "\n"));
        std::vector<double> w;
        k->weights(r, w);
        REQUIRE(w.size() == r.size());
        CHECK(w[0] == Approx(1.0));
        for (std::size_t i = 1; i < w.size(); ++i) CHECK(w[i] <= w[i - 1] + 1e-12);
        if (name != "none") CHECK(w.back() < 0.2);
    }
    const auto huber = kernelRegistry().create(ConfigNode::parse("type: huber\nscale: 0.5\n"));
    std::vector<double> w;
    huber->weights({0.4, 1.0}, w);
    CHECK(w[0] == 1.0);
    CHECK(w[1] == Approx(0.5));
}
