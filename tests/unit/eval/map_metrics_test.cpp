// Map metrics (SHINE-Mapping / PIN-SLAM protocol) on clouds whose distances follow by hand.

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "eval/map_metrics.hpp"

using namespace lidarmesh;

namespace {

// A 1 m x 1 m grid in the plane z = height, 1 cm apart (10^4 points), on voxel centres of the
// 1 cm downsampling grid, so that downsampling keeps every point.
std::vector<Eigen::Vector3d> planeGrid(double height, double x0 = 0.0) {
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 100; ++i) {
        for (int j = 0; j < 100; ++j) points.emplace_back(x0 + 0.01 * i, 0.01 * j, height);
    }
    return points;
}

MapMetricsConfig noDownsampling() {
    MapMetricsConfig c;
    c.resolution = 0.0;
    return c;
}

}  // namespace

TEST_CASE("Identical clouds score 0 m and 100 %", "[eval][map]") {
    const auto cloud = planeGrid(0.0);
    for (const double resolution : {0.0, 0.01, 0.05}) {
        MapMetricsConfig c;
        c.resolution = resolution;
        const MapMetrics m = evaluateMap(cloud, cloud, c);
        CHECK(m.accuracy == Approx(0.0).margin(1e-12));
        CHECK(m.completeness == Approx(0.0).margin(1e-12));
        CHECK(m.chamfer_l1 == Approx(0.0).margin(1e-12));
        CHECK(m.chamfer_l2 == Approx(0.0).margin(1e-12));
        CHECK(m.precision == 100.0);
        CHECK(m.recall == 100.0);
        CHECK(m.fscore == Approx(100.0));
        CHECK(m.far_fraction == 0.0);
        CHECK(m.reconstruction_points == m.ground_truth_points);
    }
    CHECK(evaluateMap(cloud, cloud, MapMetricsConfig{}).ground_truth_points == cloud.size());
    CHECK(evaluateMap(cloud, cloud, noDownsampling()).ground_truth_points == cloud.size());
}

TEST_CASE("A plane shifted by d along its normal: accuracy = completeness = d", "[eval][map]") {
    const auto gt = planeGrid(0.0);
    // Mai City defaults: threshold 0.1, truncation 0.2 (accuracy) and 2.0 (completeness).
    const MapMetricsConfig c;
    SECTION("d = 5 cm: inside the threshold") {
        const MapMetrics m = evaluateMap(planeGrid(0.05), gt, c);
        CHECK(m.accuracy == Approx(0.05).epsilon(1e-9));
        CHECK(m.completeness == Approx(0.05).epsilon(1e-9));
        CHECK(m.chamfer_l1 == Approx(0.05).epsilon(1e-9));
        CHECK(m.chamfer_l2 == Approx(0.05).epsilon(1e-9));
        CHECK(m.precision == 100.0);
        CHECK(m.recall == 100.0);
        CHECK(m.fscore == Approx(100.0));
        CHECK(m.far_fraction == 100.0);  // 5 cm > 3 cm
    }
    SECTION("d = 15 cm: beyond the threshold, inside the accuracy truncation") {
        const MapMetrics m = evaluateMap(planeGrid(0.15), gt, c);
        CHECK(m.accuracy == Approx(0.15).epsilon(1e-9));
        CHECK(m.completeness == Approx(0.15).epsilon(1e-9));
        CHECK(m.precision == 0.0);
        CHECK(m.recall == 0.0);
        CHECK(m.fscore == 0.0);
    }
    SECTION("d = 2 cm: within PUMA's 3 cm") {
        const MapMetrics m = evaluateMap(planeGrid(0.02), gt, c);
        CHECK(m.far_fraction == 0.0);
        CHECK(m.accuracy == Approx(0.02).epsilon(1e-9));
    }
}

TEST_CASE("Truncation: accuracy drops d >= trunc_acc, completeness clamps at trunc_com",
          "[eval][map]") {
    MapMetricsConfig c = noDownsampling();
    c.truncation_accuracy = 0.25;  // exact in binary, as is the distance below
    SECTION("a reconstruction exactly trunc_acc away is dropped from accuracy and precision") {
        const MapMetrics m = evaluateMap(planeGrid(0.25), planeGrid(0.0), c);
        CHECK(std::isnan(m.accuracy));
        CHECK(std::isnan(m.chamfer_l1));
        CHECK(m.precision == 0.0);
        CHECK(m.completeness == Approx(0.25));  // below trunc_com 2.0: unclamped
        CHECK(m.fscore == 0.0);
        c.truncation_accuracy = 0.2501;
        CHECK(evaluateMap(planeGrid(0.25), planeGrid(0.0), c).accuracy == Approx(0.25));
    }
    SECTION("outliers do not lower precision; missing ground truth counts trunc_com") {
        // Reconstruction: the plane exactly, plus as many points 1 m above it (dropped).
        auto rec = planeGrid(0.0);
        const auto outliers = planeGrid(1.0);
        rec.insert(rec.end(), outliers.begin(), outliers.end());
        // Ground truth: the plane, plus a second one 10 m away that the map misses entirely.
        auto gt = planeGrid(0.0);
        const auto missed = planeGrid(0.0, 10.0);
        gt.insert(gt.end(), missed.begin(), missed.end());
        const MapMetrics m = evaluateMap(rec, gt, c);
        CHECK(m.accuracy == Approx(0.0).margin(1e-12));
        CHECK(m.precision == 100.0);
        CHECK(m.completeness == Approx(0.5 * 2.0));  // half at 0, half clamped at 2 m
        CHECK(m.recall == Approx(50.0));
        CHECK(m.fscore == Approx(2 * 100.0 * 50.0 / 150.0));
        CHECK(m.chamfer_l2 == Approx(std::sqrt(0.5 * (0.0 + 0.5 * 4.0))));
        CHECK(m.far_fraction == Approx(50.0));
    }
}

TEST_CASE("far_fraction counts ground-truth points farther than far_distance", "[eval][map]") {
    // Four ground-truth points 10 m apart; the reconstruction has one point above each, at
    // 1, 2, 4 and 5 cm: two of four are beyond 3 cm.
    std::vector<Eigen::Vector3d> gt, rec;
    const double heights[] = {0.01, 0.02, 0.04, 0.05};
    for (int i = 0; i < 4; ++i) {
        gt.emplace_back(10.0 * i, 0, 0);
        rec.emplace_back(10.0 * i, 0, heights[i]);
    }
    const MapMetrics m = evaluateMap(rec, gt, noDownsampling());
    CHECK(m.far_fraction == Approx(50.0));
    CHECK(m.completeness == Approx(0.03));
    CHECK(m.accuracy == Approx(0.03));
    CHECK(m.chamfer_l2 == Approx(std::sqrt((1 + 4 + 16 + 25) / 4.0) * 0.01));
    MapMetricsConfig c = noDownsampling();
    c.far_distance = 0.045;
    CHECK(evaluateMap(rec, gt, c).far_fraction == Approx(25.0));
}

TEST_CASE("Voxel downsampling keeps the mean per voxel on Open3D's grid", "[eval][map]") {
    // Open3D's grid starts half a voxel below the minimum: 0 and 9 mm fall in different 1 cm
    // voxels ([-5, 5) and [5, 15) mm), 9 and 14 mm in the same one.
    const std::vector<Eigen::Vector3d> points = {
        {0, 0, 0}, {0.009, 0, 0}, {0.014, 0, 0}, {0.010, 0.002, 0}};
    auto out = voxelMeanDownsample(points, 0.01);
    REQUIRE(out.size() == 2);
    CHECK((out[0] - Eigen::Vector3d(0, 0, 0)).norm() < 1e-12);
    CHECK((out[1] - Eigen::Vector3d(0.011, 0.002 / 3, 0)).norm() < 1e-12);
    CHECK(voxelMeanDownsample(points, 0.0).size() == points.size());
    // Dense regions no longer outweigh sparse ones: 1000 copies of a point count once.
    std::vector<Eigen::Vector3d> dense(1000, Eigen::Vector3d(5, 5, 5));
    dense.emplace_back(0, 0, 0);
    CHECK(voxelMeanDownsample(dense, 0.01).size() == 2);
}

TEST_CASE("Mesh samples are area-uniform and reproducible", "[eval][map]") {
    // The unit square as a fan of four triangles of unequal areas around (0.8, 0.3).
    TriangleMesh mesh;
    mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.8, 0.3, 0}};
    mesh.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
    const std::size_t n = 200000;
    const auto samples = sampleMeshUniformly(mesh, n, 3);
    REQUIRE(samples.size() == n);
    // 10 x 10 cells of 0.01 m^2: 2000 samples each; the per-cell count is binomial (sd ~45),
    // so +-10 % is beyond 4 sd.
    std::vector<int> cells(100, 0);
    std::size_t outside = 0;
    for (const auto& p : samples) {
        if (p.z() != 0.0 || p.x() < 0.0 || p.x() > 1.0 || p.y() < 0.0 || p.y() > 1.0) {
            ++outside;
            continue;
        }
        const int i = std::min(9, static_cast<int>(p.x() * 10));
        const int j = std::min(9, static_cast<int>(p.y() * 10));
        ++cells[static_cast<std::size_t>(10 * i + j)];
    }
    CHECK(outside == 0);
    for (const int count : cells) {
        CHECK(count > 1800);
        CHECK(count < 2200);
    }
    CHECK(sampleMeshUniformly(mesh, 1000, 3) == sampleMeshUniformly(mesh, 1000, 3));
    CHECK(sampleMeshUniformly(mesh, 1000, 3) != sampleMeshUniformly(mesh, 1000, 4));
    // Zero-area triangles get no samples.
    mesh.vertices.emplace_back(5, 5, 5);
    mesh.triangles.emplace_back(5, 5, 5);
    for (const auto& p : sampleMeshUniformly(mesh, 1000, 3)) CHECK(p.x() <= 1.0);
}

TEST_CASE("evaluateMesh samples the mesh and scores it against the ground truth", "[eval][map]") {
    TriangleMesh square;
    square.vertices = {{0, 0, 0.02}, {0.99, 0, 0.02}, {0.99, 0.99, 0.02}, {0, 0.99, 0.02}};
    square.triangles = {{0, 1, 2}, {0, 2, 3}};
    MapMetricsConfig c;
    c.mesh_samples = 200000;  // 20 per 1 cm voxel
    const MapMetrics m = evaluateMesh(square, planeGrid(0.0), c);
    // Voxel means of the samples lie 2 cm above the grid, at most ~3 mm beside a grid point.
    CHECK(m.accuracy > 0.02);
    CHECK(m.accuracy < 0.0205);
    CHECK(m.completeness > 0.02);
    CHECK(m.completeness < 0.0205);
    CHECK(m.fscore == Approx(100.0));
    CHECK(m.far_fraction == 0.0);
    CHECK(m.reconstruction_points > 9000);
    CHECK(m.reconstruction_points <= 10000);

    TriangleMesh flat;
    flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    flat.triangles = {{0, 1, 2}};
    CHECK_THROWS_AS(evaluateMesh(flat, planeGrid(0.0), c), DataError);
    CHECK_THROWS_AS(evaluateMap({}, planeGrid(0.0), c), DataError);
}

TEST_CASE("MapMetricsConfig reads YAML with range checks", "[eval][map]") {
    const auto parse = [](const std::string& text) {
        return MapMetricsConfig::fromYaml(ConfigNode::parse(text, "map.yaml"));
    };
    const MapMetricsConfig c = parse("threshold: 0.05\nresolution: 0.02\n");
    CHECK(c.threshold == 0.05);
    CHECK(c.resolution == 0.02);
    CHECK(c.truncation_completeness == 2.0);
    CHECK(parse("{}") == MapMetricsConfig{});
    CHECK_THROWS_AS(parse("treshold: 0.05\n"), ConfigError);
    CHECK_THROWS_AS(parse("threshold: -1\n"), ConfigError);
    CHECK_THROWS_AS(parse("mesh_samples: 0\n"), ConfigError);
}
