// The voxel hash behind map: points and association: voxel_hash. Its nearest neighbour must be
// the brute-force nearest whenever that lies within one voxel; the table must survive heavy
// insert/erase churn (backward-shift deletion) without losing an entry.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <tuple>

#include "core/voxel_hash_map.hpp"
#include "core/voxel_table.hpp"

using namespace lidarmesh;

namespace {

std::vector<Eigen::Vector3d> randomPoints(std::mt19937& rng, std::size_t n, double half) {
    std::uniform_real_distribution<double> u(-half, half);
    std::vector<Eigen::Vector3d> points(n);
    for (auto& p : points) p = {u(rng), u(rng), u(rng)};
    return points;
}

}  // namespace

TEST_CASE("VoxelTable keeps every entry through insert / erase churn", "[core][voxel]") {
    VoxelTable table;
    std::set<std::tuple<int, int, int>> truth;
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> coord(-40, 40);
    for (int round = 0; round < 20000; ++round) {
        const Voxel v(coord(rng), coord(rng), coord(rng));
        const auto key = std::make_tuple(v.x(), v.y(), v.z());
        if (rng() % 3 == 0) {
            table.erase(v);
            truth.erase(key);
        } else {
            const auto [slot, inserted] = table.insert(v, static_cast<std::uint32_t>(round));
            CHECK(inserted == (truth.count(key) == 0));
            truth.insert(key);
            (void)slot;
        }
    }
    REQUIRE(table.size() == truth.size());
    for (int x = -40; x <= 40; x += 3) {
        for (int y = -40; y <= 40; y += 3) {
            for (int z = -40; z <= 40; z += 3) {
                const bool present = truth.count({x, y, z}) > 0;
                CHECK((table.find(Voxel(x, y, z)) != VoxelTable::kNone) == present);
            }
        }
    }
}

TEST_CASE("VoxelHashMap nearest equals brute force within one voxel", "[core][voxel]") {
    std::mt19937 rng(3);
    const double voxel = 0.5;
    // Far from the origin, where float world coordinates would lose millimetres.
    const Eigen::Vector3d offset(3000.0, -2000.0, 50.0);
    std::vector<Eigen::Vector3d> points = randomPoints(rng, 4000, 3.0);
    for (auto& p : points) p += offset;
    VoxelHashMap map(voxel, 1000);  // room for every point: the map holds them all
    map.insert(points, {});
    REQUIRE(map.numPoints() == points.size());

    std::vector<Eigen::Vector3d> queries = randomPoints(rng, 2000, 3.5);
    int found_within_voxel = 0;
    for (auto& q : queries) {
        q += offset;
        double best = 1e18;
        for (const auto& p : points) best = std::min(best, (p - q).squaredNorm());
        VoxelHashMap::Neighbor n;
        const bool found = map.nearest(q, voxel, n);
        if (std::sqrt(best) <= voxel * (1.0 - 1e-6)) {
            REQUIRE(found);
            // The map stores float offsets within a voxel: distances agree to 1e-6 m.
            CHECK(std::abs(std::sqrt(n.squared_distance) - std::sqrt(best)) < 1e-6);
            CHECK(std::abs((n.point - q).norm() - std::sqrt(best)) < 1e-6);
            ++found_within_voxel;
        } else {
            CHECK_FALSE(found);
        }
    }
    CHECK(found_within_voxel > 1000);
}

TEST_CASE("VoxelHashMap caps points per voxel, keeps normals, removes by range", "[core][voxel]") {
    VoxelHashMap map(1.0, 3);
    std::vector<Eigen::Vector3d> points, normals;
    for (int i = 0; i < 5; ++i) {
        points.emplace_back(0.1 + 0.1 * i, 0.5, 0.5);  // voxel (0, 0, 0)
        normals.emplace_back(0.0, 0.0, 1.0);
    }
    points.emplace_back(20.5, 0.5, 0.5);  // voxel (20, 0, 0)
    normals.emplace_back(1.0, 0.0, 0.0);
    map.insert(points, normals);
    CHECK(map.numVoxels() == 2);
    CHECK(map.numPoints() == 4);
    REQUIRE(map.hasNormals());

    VoxelHashMap::Neighbor n;
    REQUIRE(map.nearest({20.4, 0.5, 0.5}, 0.5, n));
    CHECK((n.point - Eigen::Vector3d(20.5, 0.5, 0.5)).norm() < 1e-6);
    CHECK((n.normal - Eigen::Vector3d(1.0, 0.0, 0.0)).norm() < 1e-6);

    map.removeFartherThan(Eigen::Vector3d::Zero(), 10.0);
    CHECK(map.numVoxels() == 1);
    CHECK(map.numPoints() == 3);
    CHECK_FALSE(map.nearest({20.4, 0.5, 0.5}, 0.5, n));
    REQUIRE(map.nearest({0.25, 0.5, 0.5}, 0.5, n));
    CHECK((n.point - Eigen::Vector3d(0.2, 0.5, 0.5)).norm() < 1e-6);

    const PointCloud cloud = map.toCloud();
    CHECK(cloud.size() == 3);
    CHECK(cloud.hasNormals());
}

TEST_CASE("VoxelHashMap refuses sizes its search cannot hold", "[core][voxel]") {
    CHECK_THROWS_AS(VoxelHashMap(0.0, 20), std::invalid_argument);
    CHECK_THROWS_AS(VoxelHashMap(0.5, 0), std::invalid_argument);
    CHECK_THROWS_AS(VoxelHashMap(0.5, VoxelHashMap::kMaxPointsPerVoxel + 1), std::invalid_argument);
    CHECK_NOTHROW(VoxelHashMap(0.5, VoxelHashMap::kMaxPointsPerVoxel));
}
