// Mesh PLY: our binary files round-trip exactly; other PLY files (ASCII, float32, polygons)
// are read too.
#include <cstring>
#include <filesystem>

#include <catch2/catch.hpp>

#include "io/mesh_io.hpp"
#include "support/test_data.hpp"
#include "unit/io/io_test_support.hpp"

namespace fs = std::filesystem;
using namespace lidarmesh;

namespace {

// Two triangles of a km-scale map: float32 would lose the millimetres of these positions.
TriangleMesh sampleMesh() {
    TriangleMesh mesh;
    mesh.vertices = {{1234.5671, -876.5432, 12.0001},
                     {1235.5679, -876.5431, 12.0002},
                     {1234.5673, -875.5437, 12.0003},
                     {1235.5674, -875.5438, 12.0009}};
    mesh.triangles = {{0, 1, 2}, {2, 1, 3}};
    // Normals are stored as float32; attributes too, so these are exact in float32.
    mesh.vertex_normals = {{0, 0, 1}, {0, 0.6, 0.8}, {0.5, 0.5, 0.5}, {-1, 0, 0}};
    mesh.vertex_attributes["density"] = {0.25, 1.5, 3.0, -2.0};
    mesh.vertex_attributes["observations"] = {1, 2, 30, 4000};
    return mesh;
}

}  // namespace

TEST_CASE("io: mesh PLY with normals and attributes round-trips exactly", "[io][mesh][roundtrip]") {
    const std::string path = (test::scratchDir("io_mesh") / "mesh.ply").string();
    const TriangleMesh mesh = sampleMesh();
    writePly(path, mesh);
    const TriangleMesh back = readPly(path);
    CHECK(back.vertices == mesh.vertices);
    CHECK(back.triangles == mesh.triangles);
    REQUIRE(back.vertex_normals.size() == mesh.vertex_normals.size());
    for (std::size_t i = 0; i < mesh.vertex_normals.size(); ++i) {
        CHECK(test::equalAsFloat(back.vertex_normals[i], mesh.vertex_normals[i]));
    }
    CHECK(back.vertex_attributes == mesh.vertex_attributes);
    CHECK_FALSE(fs::exists(path + ".tmp"));
}

TEST_CASE("io: mesh PLY without normals or attributes", "[io][mesh][roundtrip]") {
    const std::string path = (test::scratchDir("io_mesh_bare") / "mesh.ply").string();
    TriangleMesh mesh = sampleMesh();
    mesh.vertex_normals.clear();
    mesh.vertex_attributes.clear();
    writePly(path, mesh);
    const TriangleMesh back = readPly(path);
    CHECK(back.vertices == mesh.vertices);
    CHECK(back.triangles == mesh.triangles);
    CHECK(back.vertex_normals.empty());
    CHECK(back.vertex_attributes.empty());
}

TEST_CASE("io: an ASCII PLY with a quad and colours is read", "[io][mesh]") {
    const std::string path = (test::scratchDir("io_mesh_ascii") / "quad.ply").string();
    test::writeText(path,
                    "ply\r\nformat ascii 1.0\r\ncomment from another tool\r\n"
                    "element vertex 4\r\nproperty float x\r\nproperty float y\r\n"
                    "property float z\r\nproperty uchar red\r\n"
                    "element face 1\r\nproperty list uchar int vertex_index\r\nend_header\r\n"
                    "0 0 0 255\r\n1 0 0 0\r\n1 1 0 0\r\n0 1 0 0\r\n4 0 1 2 3\r\n");
    const TriangleMesh mesh = readPly(path);
    REQUIRE(mesh.vertices.size() == 4);
    CHECK(mesh.vertices[2] == Eigen::Vector3d(1, 1, 0));
    REQUIRE(mesh.triangles.size() == 2);  // the quad as a fan
    CHECK(mesh.triangles[0] == Eigen::Vector3i(0, 1, 2));
    CHECK(mesh.triangles[1] == Eigen::Vector3i(0, 2, 3));
    CHECK(mesh.vertex_attributes.at("red") == std::vector<double>{255, 0, 0, 0});
}

TEST_CASE("io: a big-endian float32 PLY is read", "[io][mesh]") {
    const std::string path = (test::scratchDir("io_mesh_be") / "be.ply").string();
    std::string body;
    for (const float v : {1.5f, -2.0f, 3.25f}) {
        char bytes[4];
        std::memcpy(bytes, &v, 4);
        body.append({bytes[3], bytes[2], bytes[1], bytes[0]});
    }
    test::writeText(path,
                    "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\n"
                    "property float y\nproperty float z\nend_header\n" +
                        body);
    const TriangleMesh mesh = readPly(path);
    REQUIRE(mesh.vertices.size() == 1);
    CHECK(mesh.vertices[0] == Eigen::Vector3d(1.5, -2.0, 3.25));
}

TEST_CASE("io: truncated and inconsistent mesh PLY files are refused", "[io][mesh][errors]") {
    const fs::path dir = test::scratchDir("io_mesh_bad");
    const std::string path = (dir / "mesh.ply").string();
    writePly(path, sampleMesh());
    fs::resize_file(path, fs::file_size(path) - 3);
    REQUIRE_DATA_ERROR(
        readPly(path),
        Catch::Contains(path) && Catch::Contains("ends inside element 'face' (item 1 of 2)"));

    test::writeText(dir / "index.ply",
                    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                    "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
    REQUIRE_DATA_ERROR(readPly((dir / "index.ply").string()),
                       Catch::Contains("index.ply") &&
                           Catch::Contains("face 0 references vertex 3") &&
                           Catch::Contains("valid indices are integers 0..2"));

    test::writeText(dir / "novertex.ply", "ply\nformat ascii 1.0\nelement face 0\nend_header\n");
    REQUIRE_DATA_ERROR(readPly((dir / "novertex.ply").string()),
                       Catch::Contains("no 'vertex' element"));
}

TEST_CASE("io: an ASCII PLY holds one item a line: a value too many or too few is an error",
          "[io][mesh][errors]") {
    const fs::path dir = test::scratchDir("io_mesh_ascii_lines");
    const std::string header =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    // Read as one stream of numbers, the extra value shifted every later vertex.
    test::writeText(dir / "extra.ply", header + "0 0 0 7\n1 0 0 7\n0 1 0 7\n3 0 1 2\n");
    REQUIRE_DATA_ERROR(readPly((dir / "extra.ply").string()),
                       Catch::Contains("extra.ply:10") && Catch::Contains("more values") &&
                           Catch::Contains("'vertex' item holds (x y z)"));
    test::writeText(dir / "short.ply", header + "0 0\n0 1 0 0\n0 1 0\n3 0 1 2\n\n\n\n");
    REQUIRE_DATA_ERROR(readPly((dir / "short.ply").string()),
                       Catch::Contains("short.ply:10") && Catch::Contains("line ends before"));
    test::writeText(dir / "face.ply", header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 0\n");
    REQUIRE_DATA_ERROR(readPly((dir / "face.ply").string()),
                       Catch::Contains("face.ply:13") &&
                           Catch::Contains("'face' item holds (vertex_indices (a list))"));
    // Blank lines between items, trailing blanks and CR LF are fine.
    test::writeText(dir / "blank.ply", header + "0 0 0 \r\n\n1 0 0\t\n0 1 0\n3 0 1 2");
    CHECK(readPly((dir / "blank.ply").string()).triangles.size() == 1);
}

TEST_CASE("io: a mesh that cannot be written is a DataError naming the file",
          "[io][mesh][errors]") {
    const fs::path dir = test::scratchDir("io_mesh_unwritable");
    TriangleMesh mesh = sampleMesh();
    mesh.vertex_attributes["bad name"] = {1, 2, 3, 4};
    const std::string path = (dir / "mesh.ply").string();
    REQUIRE_DATA_ERROR(writePly(path, mesh),
                       Catch::Contains(path) && Catch::Contains("attribute name 'bad name'"));
    CHECK_FALSE(fs::exists(path));
    const std::string nowhere = (dir / "no/such/folder/mesh.ply").string();
    REQUIRE_DATA_ERROR(writePly(nowhere, sampleMesh()),
                       Catch::Contains(nowhere) && Catch::Contains("cannot create"));
}
