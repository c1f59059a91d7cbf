// Mesh decimation (fusion/mesh_decimation.hpp): welding removes every duplicate vertex and
// leaves the surface unchanged; decimation keeps its measured error within the bound, checked
// here independently of the decimator's own check, on a dense plane (which it must shrink to
// a few triangles) and on a bumpy surface (which it must not flatten).

#include <cmath>
#include <random>
#include <set>

#include <catch2/catch.hpp>

#include "fusion/mesh_decimation.hpp"

using namespace lidarmesh;

namespace {

// z = height(x, y) on an n x n grid of cells `step` wide, as separate tiles of `tile` cells
// each with its own copy of the vertices on the tiles' shared edges (as windows and blocks
// that meet hold them).
template <class Height>
TriangleMesh tiledGrid(int n, int tile, double step, Height height) {
    TriangleMesh m;
    for (int ti = 0; ti < n; ti += tile) {
        for (int tj = 0; tj < n; tj += tile) {
            const int base = static_cast<int>(m.vertices.size());
            const int k = tile + 1;
            for (int a = 0; a <= tile; ++a) {
                for (int b = 0; b <= tile; ++b) {
                    const double x = (ti + a) * step, y = (tj + b) * step;
                    m.vertices.emplace_back(x, y, height(x, y));
                }
            }
            for (int a = 0; a < tile; ++a) {
                for (int b = 0; b < tile; ++b) {
                    const int v = base + a * k + b;
                    m.triangles.emplace_back(v, v + k, v + k + 1);
                    m.triangles.emplace_back(v, v + k + 1, v + 1);
                }
            }
        }
    }
    m.computeTriangleNormals();
    return m;
}

std::set<std::tuple<double, double, double>> positions(const TriangleMesh& m) {
    std::set<std::tuple<double, double, double>> out;
    for (const auto& v : m.vertices) out.emplace(v.x(), v.y(), v.z());
    return out;
}

}  // namespace

TEST_CASE("mesh decimation: welding merges every duplicate vertex and keeps the surface",
          "[fusion][decimation]") {
    const TriangleMesh tiles =
        tiledGrid(16, 4, 0.1, [](double x, double y) { return 0.05 * std::sin(3 * x + y); });
    const TriangleMesh welded = weldVertices(tiles);
    CHECK(tiles.vertices.size() == 16u * 25u);
    CHECK(welded.vertices.size() == 17u * 17u);  // one vertex per grid point
    CHECK(positions(welded) == positions(tiles));
    REQUIRE(welded.triangles.size() == tiles.triangles.size());
    // The same triangles, corner for corner.
    std::multiset<std::vector<double>> a, b;
    for (const auto& t : tiles.triangles) {
        std::vector<double> corners;
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) corners.push_back(tiles.vertices[t[k]][c]);
        a.insert(corners);
    }
    for (const auto& t : welded.triangles) {
        std::vector<double> corners;
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) corners.push_back(welded.vertices[t[k]][c]);
        b.insert(corners);
    }
    CHECK(a == b);
    CHECK(sampledDistance(tiles, welded, 0.01) < 1e-12);
}

TEST_CASE("mesh decimation: a plane shrinks, and the error stays within the bound",
          "[fusion][decimation]") {
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.001);
    const TriangleMesh plane = tiledGrid(40, 40, 0.1, [&](double, double) { return noise(rng); });
    MeshDecimationConfig config;
    config.max_error = 0.01;
    MeshDecimationReport report;
    const TriangleMesh out = decimateMesh(plane, config, &report);
    CHECK(report.input_triangles == plane.triangles.size());
    INFO("attempts " << report.attempts << " error " << report.measured_error << " tiles "
                     << report.tiles << " kept " << report.tiles_kept);
    CHECK(out.triangles.size() < plane.triangles.size() / 10);
    CHECK(report.measured_error <= config.max_error);
    // Measured here on denser samples than the decimator's own check.
    const double error =
        std::max(sampledDistance(plane, out, 0.05), sampledDistance(out, plane, 0.05));
    CHECK(error <= config.max_error);
    CHECK(out.triangle_normals.size() == out.triangles.size());
}

TEST_CASE("mesh decimation: a bumpy surface keeps its shape within the bound",
          "[fusion][decimation]") {
    const TriangleMesh bumps = tiledGrid(
        40, 8, 0.1, [](double x, double y) { return 0.2 * std::sin(2.0 * x) * std::cos(1.5 * y); });
    for (const double bound : {0.002, 0.01, 0.03}) {
        MeshDecimationConfig config;
        config.max_error = bound;
        MeshDecimationReport report;
        const TriangleMesh out = decimateMesh(bumps, config, &report);
        INFO("bound " << bound);
        CHECK(out.triangles.size() < bumps.triangles.size());
        const double error =
            std::max(sampledDistance(bumps, out, 0.1), sampledDistance(out, bumps, 0.1));
        CHECK(error <= bound);
        CHECK(report.measured_error == Approx(error).margin(1e-12));
    }
    // 0: welded only.
    MeshDecimationConfig weld_only;
    weld_only.max_error = 0.0;
    CHECK(decimateMesh(bumps, weld_only).triangles.size() == bumps.triangles.size());
}

TEST_CASE("mesh decimation: welding keeps first copies in order, drops repeats and collapses",
          "[fusion][decimation]") {
    TriangleMesh m;
    // 0 and 3 are one position (+0.0 and -0.0), so are 1 and 4; 5 is 2's twin.
    m.vertices = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {-0.0, 0.0, -0.0},
                  {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {1.0, 1.0, 0.0}};
    m.triangles = {
        {1, 6, 2},  // kept first
        {3, 4, 5},  // the triangle below, through other copies: kept, it comes first of them
        {0, 1, 2},  // a repeat of the one before (same corners, same winding): dropped
        {4, 2, 3},  // the same again, rotated: dropped
        {0, 2, 1},  // its flipped twin (the other face of a thin wall): kept
        {0, 3, 6},  // collapses onto an edge once welded: dropped
    };
    const TriangleMesh w = weldVertices(m);
    REQUIRE(w.vertices.size() == 4);
    // Welded onto the lowest index of each position; the vertices keep their order.
    CHECK(w.vertices[0] == Eigen::Vector3d(0.0, 0.0, 0.0));
    CHECK(w.vertices[1] == Eigen::Vector3d(1.0, 0.0, 0.0));
    CHECK(w.vertices[2] == Eigen::Vector3d(0.0, 1.0, 0.0));
    CHECK(w.vertices[3] == Eigen::Vector3d(1.0, 1.0, 0.0));
    REQUIRE(w.triangles.size() == 3);
    CHECK(w.triangles[0] == Eigen::Vector3i(1, 3, 2));
    CHECK(w.triangles[1] == Eigen::Vector3i(0, 1, 2));
    CHECK(w.triangles[2] == Eigen::Vector3i(0, 2, 1));
}
