// fuser: {type: mesh_window}: a wall seen by two windows (3 cm apart, as pose drift leaves
// them) becomes one sheet, each part from the window that saw it closer; the reference's
// stacking keeps two; opposite faces of a thin wall both stay; exact duplicates go; with
// max_error a window is decimated within that bound.

#include <catch2/catch.hpp>

#include "fusion/mesh_decimation.hpp"
#include "fusion/mesh_window_fuser.hpp"
#include "unit/meshing/mesh_test_support.hpp"

using namespace lidarmesh;

namespace {

// The wall x = x0 for y in [y0, y1], z in [0, 3], triangles `h` wide, facing -x (or +x), with
// the view distance from a sensor at (x0 - 5, sensor_y, 1.5).
TriangleMesh gridWall(double x0, double y0, double y1, double sensor_y, bool facing_minus_x = true,
                      double h = 0.1) {
    TriangleMesh m;
    const int ny = static_cast<int>(std::lround((y1 - y0) / h)),
              nz = static_cast<int>(std::lround(3.0 / h));
    for (int i = 0; i <= ny; ++i) {
        for (int k = 0; k <= nz; ++k) m.vertices.emplace_back(x0, y0 + i * h, k * h);
    }
    auto id = [&](int i, int k) { return i * (nz + 1) + k; };
    for (int i = 0; i < ny; ++i) {
        for (int k = 0; k < nz; ++k) {
            // (y, z+h) - (y, z) x (y+h, z) - (y, z) points to -x.
            Eigen::Vector3i t1(id(i, k), id(i, k + 1), id(i + 1, k));
            Eigen::Vector3i t2(id(i + 1, k), id(i, k + 1), id(i + 1, k + 1));
            if (!facing_minus_x) {
                std::swap(t1[1], t1[2]);
                std::swap(t2[1], t2[2]);
            }
            m.triangles.push_back(t1);
            m.triangles.push_back(t2);
        }
    }
    const Eigen::Vector3d sensor(facing_minus_x ? x0 - 5.0 : x0 + 5.0, sensor_y, 1.5);
    auto& view = m.vertex_attributes["view_distance"];
    for (const auto& v : m.vertices) view.push_back((v - sensor).norm());
    m.computeTriangleNormals();
    return m;
}

struct SheetCount {
    int rays = 0, none = 0, one = 0, more = 0;
};

// Rays along +x through the wall at y in [y0, y1], z in (0, 3).
SheetCount countSheets(const TriangleMesh& mesh, double y0, double y1) {
    const EmbreeScene scene(mesh);
    SheetCount c;
    for (double y = y0; y <= y1; y += 0.037) {
        for (double z = 0.05; z < 2.95; z += 0.13) {
            const int n = test::sheetsAlong(scene, {-0.5, y, z}, {1.0, 0.0, 0.0});
            ++c.rays;
            (n == 0 ? c.none : n == 1 ? c.one : c.more)++;
        }
    }
    return c;
}

// x of the first surface along +x at (y, z).
double surfaceX(const TriangleMesh& mesh, double y, double z) {
    const EmbreeScene scene(mesh);
    std::vector<RayHit> hits;
    scene.intersect({Eigen::Vector3d(-0.5, y, z)}, {Eigen::Vector3d(1.0, 0.0, 0.0)}, 0.0, 1.0,
                    hits);
    return hits[0].hit() ? -0.5 + hits[0].t : std::nan("");
}

MeshWindowFuser fuser(const std::string& merge) {
    MeshWindowFuser::Config c;
    c.merge = merge;
    return MeshWindowFuser(c);
}

}  // namespace

TEST_CASE("mesh_window fuser: a wall seen by two windows is one sheet", "[fusion][fus]") {
    // Window A sees y in [0, 8] from y = 2; window B, 3 cm off, sees y in [4, 12] from y = 10.
    const TriangleMesh a = gridWall(0.0, 0.0, 8.0, 2.0);
    const TriangleMesh b = gridWall(0.03, 4.0, 12.0, 10.0);

    TriangleMesh stacked;
    fuser("none").fuse(stacked, a);
    fuser("none").fuse(stacked, b);
    const SheetCount before = countSheets(stacked, 4.2, 7.8);
    // The reference's duplicate removal leaves the overlap doubled.
    CHECK(before.more == before.rays);

    for (const std::string merge : {"nearest_view", "first_window"}) {
        INFO("merge " << merge);
        TriangleMesh global;
        fuser(merge).fuse(global, a);
        fuser(merge).fuse(global, b);
        global.validate("global mesh");
        const SheetCount overlap = countSheets(global, 4.2, 7.8);
        const SheetCount all = countSheets(global, 0.05, 11.95);
        WARN(merge << ": overlap " << overlap.one << " of " << overlap.rays
                   << " rays cross one sheet, " << overlap.more << " more, " << overlap.none
                   << " none; whole wall " << all.one << "/" << all.rays);
        CHECK(overlap.more == 0);
        CHECK(overlap.one >= 0.97 * overlap.rays);
        CHECK(all.one >= 0.98 * all.rays);
        // Where each window was the closer view, its sheet is the one kept.
        CHECK(surfaceX(global, 1.0, 1.5) == Approx(0.0).margin(1e-9));
        CHECK(surfaceX(global, 11.0, 1.5) == Approx(0.03).margin(1e-9));
        CHECK(surfaceX(global, 4.5, 1.5) == Approx(0.0).margin(1e-9));
        CHECK(surfaceX(global, 7.5, 1.5) ==
              Approx(merge == "nearest_view" ? 0.03 : 0.0).margin(1e-9));
    }
}

TEST_CASE("mesh_window fuser: the two faces of a thin wall both stay", "[fusion][fus]") {
    TriangleMesh global;
    fuser("nearest_view").fuse(global, gridWall(0.0, 0.0, 8.0, 2.0, true));
    fuser("nearest_view").fuse(global, gridWall(0.05, 0.0, 8.0, 6.0, false));
    const SheetCount c = countSheets(global, 0.2, 7.8);
    CHECK(c.more == c.rays);
}

TEST_CASE("mesh_window fuser: fusing the same window twice adds nothing", "[fusion][fus]") {
    const TriangleMesh a = gridWall(0.0, 0.0, 4.0, 2.0);
    for (const std::string merge : {"none", "nearest_view"}) {
        INFO("merge " << merge);
        TriangleMesh global;
        fuser(merge).fuse(global, a);
        fuser(merge).fuse(global, a);
        CHECK(global.vertices.size() == a.vertices.size());
        CHECK(global.triangles.size() == a.triangles.size());
    }
}

TEST_CASE("mesh_window fuser: with max_error a window joins decimated, within the bound",
          "[fusion][fus][decimation]") {
    const TriangleMesh wall = gridWall(0.0, 0.0, 4.0, 2.0);
    MeshWindowFuser::Config c;
    c.max_error = 0.01;
    TriangleMesh global;
    MeshWindowFuser(c).fuse(global, wall);
    // A flat wall needs few triangles, not 2 per 10 cm cell (its border is kept: 140 edges,
    // so about as many triangles); it still blocks every ray.
    CHECK(global.triangles.size() < wall.triangles.size() / 10);
    const SheetCount sheets = countSheets(global, 0.2, 3.8);
    CHECK(sheets.one == sheets.rays);
    CHECK(std::max(sampledDistance(wall, global, 0.05), sampledDistance(global, wall, 0.05)) <=
          0.01);
    CHECK(global.hasAttribute("view_distance"));
}
