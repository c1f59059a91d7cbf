#include <catch2/catch.hpp>

#include "core/triangle_mesh.hpp"

using namespace lidarmesh;

namespace {

// A tent of two triangles meeting at an angle, shifted by `x`.
TriangleMesh tent(double x) {
    TriangleMesh m;
    m.vertices = {{x, 0, 0}, {x + 1, 0, 0}, {x, 1, 1}, {x + 1, 1, 1}, {x, 2, 0}};
    m.triangles = {{0, 1, 2}, {2, 1, 3}, {2, 3, 4}};
    return m;
}

}  // namespace

TEST_CASE("vertex normals of an appended part are those the part has on its own", "[core][mesh]") {
    TriangleMesh a = tent(0.0);
    TriangleMesh b = tent(5.0);
    b.triangles.pop_back();  // the parts differ
    a.computeVertexNormals();
    b.computeVertexNormals();

    TriangleMesh joined = tent(0.0);
    joined.computeVertexNormals();
    const std::size_t first_vertex = joined.vertices.size();
    const std::size_t first_triangle = joined.triangles.size();
    TriangleMesh part = tent(5.0);
    part.triangles.pop_back();
    for (const auto& v : part.vertices) joined.vertices.push_back(v);
    for (const auto& t : part.triangles) {
        joined.triangles.push_back(t + Eigen::Vector3i::Constant(static_cast<int>(first_vertex)));
    }
    joined.computeVertexNormals(first_vertex, first_triangle);

    REQUIRE(joined.vertex_normals.size() == a.vertices.size() + b.vertices.size());
    for (std::size_t i = 0; i < a.vertices.size(); ++i) {
        CHECK(joined.vertex_normals[i] == a.vertex_normals[i]);  // bit for bit
    }
    for (std::size_t i = 0; i < b.vertices.size(); ++i) {
        CHECK(joined.vertex_normals[first_vertex + i] == b.vertex_normals[i]);
    }
    // Vertex 4 of the part has no triangle left: no normal, not its neighbour's.
    CHECK(joined.vertex_normals[first_vertex + 4] == Eigen::Vector3d::Zero());
}
