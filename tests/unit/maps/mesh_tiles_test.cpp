// The mesh map's tiled global mesh (maps/detail/mesh_tiles.hpp): tiles hold exactly the mesh
// they were given, welded where they meet; spilling to disk changes nothing; mesh.ply streamed
// from the tiles is the file writePly writes for the joined mesh; decimated final tiles stay
// within their bound and welded.

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <set>

#include "fusion/mesh_decimation.hpp"
#include "io/mesh_io.hpp"
#include "maps/detail/mesh_tiles.hpp"
#include "support/test_data.hpp"

namespace lidarmesh {

namespace {

using maps_detail::MeshTiles;

// A gently rolling ground with a wall, `w` x `h` metres at `step`, with two attributes, and
// vertices at positions no tile grid would hit exactly.
TriangleMesh terrain(double x0, double y0, double w, double h, double step) {
    TriangleMesh m;
    const int nx = static_cast<int>(w / step) + 1, ny = static_cast<int>(h / step) + 1;
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            const double x = x0 + i * step + 0.0123, y = y0 + j * step + 0.0456;
            const double z = 0.3 * std::sin(0.1 * x) + 0.2 * std::cos(0.13 * y) +
                             (x > x0 + 0.6 * w ? 2.0 : 0.0);  // a step: a wall's worth of slope
            m.vertices.push_back(MeshTiles::snapped({x, y, z}));
            m.vertex_attributes["density"].push_back(i + j);
            m.vertex_attributes["view_distance"].push_back(0.25 * i);
        }
    }
    for (int j = 0; j + 1 < ny; ++j) {
        for (int i = 0; i + 1 < nx; ++i) {
            const int a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
            m.triangles.emplace_back(a, b, d);
            m.triangles.emplace_back(a, d, c);
        }
    }
    return m;
}

// Each triangle as its three corners, sorted: geometry independent of vertex order.
std::multiset<std::array<double, 9>> triangleSet(const TriangleMesh& m) {
    std::multiset<std::array<double, 9>> out;
    for (const auto& t : m.triangles) {
        std::array<std::array<double, 3>, 3> c;
        for (int k = 0; k < 3; ++k)
            c[k] = {m.vertices[t[k]].x(), m.vertices[t[k]].y(), m.vertices[t[k]].z()};
        std::sort(c.begin(), c.end());
        out.insert(
            {c[0][0], c[0][1], c[0][2], c[1][0], c[1][1], c[1][2], c[2][0], c[2][1], c[2][2]});
    }
    return out;
}

std::size_t distinctPositions(const TriangleMesh& m) {
    std::set<std::array<double, 3>> s;
    for (const auto& v : m.vertices) s.insert({v.x(), v.y(), v.z()});
    return s.size();
}

std::string bytesOf(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The same sequence of fusions, as a mesh map drives its tiles: put, take a region, put it
// back, finalise what the sensor left behind.
void drive(MeshTiles& tiles, double max_error) {
    tiles.put(terrain(0.0, 0.0, 60.0, 30.0, 0.5));
    TriangleMesh near = tiles.take({40.0, -1.0, -5.0}, {70.0, 31.0, 5.0});
    near.append(terrain(60.5, 0.0, 30.0, 30.0, 0.5));
    tiles.put(near);
    tiles.finalizeFarFrom({{90.0, 15.0, 0.0}}, 30.0, max_error);
    near = tiles.take({85.0, -1.0, -5.0}, {95.0, 31.0, 5.0});
    tiles.put(near);
}

}  // namespace

TEST_CASE("mesh tiles hold exactly the mesh they were given, each vertex once", "[maps][tiles]") {
    const TriangleMesh mesh = terrain(-20.0, -7.0, 70.0, 40.0, 0.5);
    MeshTiles tiles(16.0);
    tiles.put(mesh);
    const TriangleMesh joined = tiles.joined();
    CHECK(tiles.sizes().tiles > 6);
    CHECK(joined.triangles.size() == mesh.triangles.size());
    CHECK(joined.vertices.size() == mesh.vertices.size());  // cut vertices welded again
    CHECK(distinctPositions(joined) == joined.vertices.size());
    CHECK(triangleSet(joined) == triangleSet(mesh));
    CHECK(joined.vertex_attributes.count(MeshTiles::kCutAttribute) == 0);
    CHECK(joined.vertex_attributes.at("density").size() == joined.vertices.size());

    // take() of everything gives the mesh back with its cuts marked; put() of it is lossless.
    TriangleMesh all = tiles.take({-1e3, -1e3, -1e3}, {1e3, 1e3, 1e3});
    CHECK(tiles.sizes().tiles == 0);
    CHECK(triangleSet(all) == triangleSet(mesh));
    tiles.put(all);
    CHECK(triangleSet(tiles.joined()) == triangleSet(mesh));
}

TEST_CASE("spilling tiles to disk changes neither the mesh nor mesh.ply", "[maps][tiles]") {
    const auto dir = test::scratchDir("mesh_tiles_spill");
    MeshTiles in_memory(16.0), spilled(16.0);
    spilled.spillTo((dir / "tiles").string());
    drive(in_memory, 0.0);
    drive(spilled, 0.0);
    REQUIRE(spilled.sizes().spilled_tiles > 0);
    CHECK(spilled.sizes().memory_geometry < in_memory.sizes().memory_geometry);
    CHECK(std::filesystem::exists(dir / "tiles" / "index.csv"));

    in_memory.writePly((dir / "a.ply").string());
    spilled.writePly((dir / "b.ply").string());
    writePly((dir / "c.ply").string(), in_memory.joined());
    CHECK(bytesOf(dir / "a.ply") == bytesOf(dir / "b.ply"));
    CHECK(bytesOf(dir / "a.ply") == bytesOf(dir / "c.ply"));  // streamed = written at once

    const TriangleMesh expected = [] {
        TriangleMesh m = terrain(0.0, 0.0, 60.0, 30.0, 0.5);
        m.append(terrain(60.5, 0.0, 30.0, 30.0, 0.5));
        return m;
    }();
    CHECK(triangleSet(readPly((dir / "b.ply").string())) == triangleSet(expected));
}

TEST_CASE("decimated final tiles stay within their bound and welded", "[maps][tiles]") {
    const double bound = 0.01;
    MeshTiles tiles(16.0);
    drive(tiles, bound);
    MeshTiles exact(16.0);
    drive(exact, 0.0);
    const TriangleMesh small = tiles.joined(), full = exact.joined();
    CHECK(small.triangles.size() < full.triangles.size() * 3 / 4);  // 40 of 90 m final
    CHECK(distinctPositions(small) == small.vertices.size());
    CHECK(sampledDistance(small, full, 1.0) <= bound);
    CHECK(sampledDistance(full, small, 1.0) <= bound);
}

}  // namespace lidarmesh
