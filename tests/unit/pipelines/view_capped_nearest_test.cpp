#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "pipelines/view/capped_nearest.hpp"

using lidarmesh::view::CappedNearest;

TEST_CASE("view: the capped ground-truth distance is exact below the cap and the cap above it",
          "[view][pipelines]") {
    std::mt19937 rng(11);
    // Points on two planes 20 cm apart and a scatter, far from the origin (float offsets).
    std::uniform_real_distribution<double> u(0.0, 4.0), n(-0.02, 0.02);
    std::vector<Eigen::Vector3d> points;
    const Eigen::Vector3d far(4000.0, -2500.0, 30.0);
    for (int i = 0; i < 4000; ++i) points.push_back(far + Eigen::Vector3d(u(rng), u(rng), n(rng)));
    for (int i = 0; i < 4000; ++i) {
        points.push_back(far + Eigen::Vector3d(u(rng), u(rng), 0.2 + n(rng)));
    }
    const double cap = 0.1;
    const CappedNearest grid(points, cap);
    CHECK(grid.size() == points.size());
    std::uniform_real_distribution<double> q(-0.3, 4.3), qz(-0.3, 0.5);
    int below = 0, capped = 0;
    for (int i = 0; i < 3000; ++i) {
        const Eigen::Vector3d p = far + Eigen::Vector3d(q(rng), q(rng), qz(rng));
        double best = std::numeric_limits<double>::infinity();
        for (const auto& x : points) best = std::min(best, (x - p).norm());
        const double d = grid.distance(p);
        if (best < cap) {
            ++below;
            CHECK(d == Approx(best).margin(1e-5));  // float offsets: micrometres
        } else {
            ++capped;
            CHECK(d == cap);
        }
    }
    // Both sides of the cap were exercised.
    CHECK(below > 1000);
    CHECK(capped > 300);
    CHECK(CappedNearest({}, cap).distance(far) == cap);
    CHECK_THROWS(CappedNearest(points, 0.0));
}
