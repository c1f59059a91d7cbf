// map: {type: tsdf} in a simulated box room (8 m x 6 m x 3 m, a 64-beam LiDAR with 2 cm range
// noise, 10 scans along a 0.9 m path): the extracted mesh lies within one voxel of the true
// walls and covers what the sensor saw; the zero crossing is the same to within 1 cm for
// another noise seed; the target is a mesh with normals towards the sensor.

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "core/kdtree.hpp"
#include "maps/tsdf_map.hpp"
#include "unit/maps/room_scans.hpp"

using namespace lidarmesh;
using namespace lidarmesh::room_test;

namespace {

std::unique_ptr<TsdfMap> buildTsdf(const std::string& yaml, const RoomScans& data) {
    auto map = mapRegistry().create(ConfigNode::parse(yaml, "map.yaml"));
    auto* tsdf = dynamic_cast<TsdfMap*>(map.get());
    REQUIRE(tsdf != nullptr);
    map.release();
    std::unique_ptr<TsdfMap> out(tsdf);
    for (std::size_t i = 0; i < data.scans.size(); ++i)
        out->integrate(data.scans[i], data.poses[i]);
    return out;
}

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// The zero crossing of the field along the wall's inward normal through q, as an offset from
// the wall [m]; nullopt where the field is not observed.
std::optional<double> zeroCrossing(const TsdfMap& map, const Eigen::Vector3d& q) {
    Eigen::Vector3d n;
    const double d = wallDistance(q, &n);
    const Eigen::Vector3d on_wall = q - d * n;
    double lo = -0.15, hi = 0.15;
    const auto f_lo = map.signedDistance(on_wall + lo * n);
    const auto f_hi = map.signedDistance(on_wall + hi * n);
    if (!f_lo || !f_hi || *f_lo > 0.0 || *f_hi < 0.0) return std::nullopt;
    for (int k = 0; k < 30; ++k) {
        const double mid = 0.5 * (lo + hi);
        const auto f = map.signedDistance(on_wall + mid * n);
        if (!f) return std::nullopt;
        (*f < 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

}  // namespace

TEST_CASE("tsdf map: the mesh of a box room is within one voxel of its walls", "[maps][tsdf]") {
    const RoomScans data = roomScans(1);
    for (const std::string yaml :
         {"type: tsdf\n", "type: tsdf\nweighting: linear\nspace_carving: true\n"}) {
        INFO(yaml);
        const auto map = buildTsdf(yaml, data);
        const TriangleMesh mesh = *map->mesh();
        REQUIRE(mesh.triangles.size() > 10000);
        std::vector<double> error;
        for (const auto& v : mesh.vertices) error.push_back(wallDistance(v));
        const double worst = *std::max_element(error.begin(), error.end());
        INFO("vertices " << mesh.vertices.size() << ", median " << quantile(error, 0.5)
                         << " m, 99 % " << quantile(error, 0.99) << " m, max " << worst << " m");
        CHECK(worst < 0.1);
        // Complete: the observed surface is within a voxel of a mesh vertex.
        const KdTree3d tree(mesh.vertices);
        std::size_t near = 0, total = 0;
        for (std::size_t i = 0; i < data.observed.size(); i += 7, ++total) {
            std::size_t index;
            double d2;
            tree.nearest(data.observed[i], index, d2);
            if (d2 < 0.1 * 0.1) ++near;
        }
        const double covered = double(near) / double(total);
        INFO("observed points within a voxel of the mesh: " << 100.0 * covered << " %");
        CHECK(covered > 0.97);
        // Normals face the free space, i.e. the room's inside.
        std::size_t inward = 0;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            Eigen::Vector3d n;
            wallDistance(mesh.vertices[mesh.triangles[t][0]], &n);
            if (mesh.triangle_normals[t].dot(n) > 0.0) ++inward;
        }
        CHECK(double(inward) / double(mesh.triangles.size()) > 0.99);
    }
}

TEST_CASE("tsdf map: the zero crossing moves less than 1 cm when the noise seed changes",
          "[maps][tsdf]") {
    const RoomScans a = roomScans(1), b = roomScans(2);
    const auto map_a = buildTsdf("type: tsdf\n", a);
    const auto map_b = buildTsdf("type: tsdf\n", b);
    std::vector<double> shift, offset;
    for (std::size_t i = 0; i < a.observed.size(); i += 37) {
        // Probes along a wall's normal, two truncations (0.6 m) clear of the room's edges,
        // where the fields of two walls meet.
        double second;
        wallDistance(a.observed[i], nullptr, &second);
        if (second < 0.6) continue;
        const auto za = zeroCrossing(*map_a, a.observed[i]);
        const auto zb = zeroCrossing(*map_b, a.observed[i]);
        if (!za || !zb) continue;
        shift.push_back(std::abs(*za - *zb));
        offset.push_back(std::abs(*za));
    }
    REQUIRE(shift.size() > 1000);
    double rms = 0.0;
    for (double s : shift) rms += s * s;
    rms = std::sqrt(rms / static_cast<double>(shift.size()));
    INFO("probes " << shift.size() << ": shift rms " << rms << " m, 99 % " << quantile(shift, 0.99)
                   << " m, max " << *std::max_element(shift.begin(), shift.end())
                   << " m; offset from the true wall median " << quantile(offset, 0.5) << " m");
    CHECK(quantile(shift, 0.99) < 0.01);
    CHECK(*std::max_element(shift.begin(), shift.end()) < 0.02);
    CHECK(rms < 0.005);
    CHECK(quantile(offset, 0.5) < 0.01);
}

TEST_CASE("tsdf map: a mesh target with triangle normals, re-extracted every k scans",
          "[maps][tsdf]") {
    const RoomScans data = roomScans(1);
    const auto map =
        buildTsdf("type: tsdf\nremesh_every: 4\ntarget_range: 3.0\nprune_every: 5\n", data);
    CHECK(map->provides() == std::vector<TargetKind>{TargetKind::Mesh});
    const RegistrationTarget target = map->target();
    REQUIRE(target.has(TargetKind::Mesh));
    CHECK(target.version == 3u);  // after scans 1, 5 and 9
    CHECK(target.mesh->triangle_normals.size() == target.mesh->triangles.size());
    // Only the 3 m cube around the sensor of scan 9 is meshed for the target.
    const Eigen::Vector3d origin = data.poses[8].translation();
    for (const auto& v : target.mesh->vertices) {
        CHECK((v - origin).cwiseAbs().maxCoeff() < 3.0 + 0.1);
    }
    CHECK(map->memoryBytes() > 0);
    const auto parts = map->memoryParts();
    REQUIRE(parts.size() == 1);  // one grid of packed distances and weights
    CHECK(parts[0].first == "tsdf_grid");
    CHECK(parts[0].second == map->memoryBytes());
}

TEST_CASE("tsdf map: weight pruning removes the lightly observed samples", "[maps][tsdf]") {
    const RoomScans data = roomScans(1);
    const auto full = buildTsdf("type: tsdf\nweighting: linear\n", data);
    const auto pruned =
        buildTsdf("type: tsdf\nweighting: linear\nmin_weight: 2.0\nprune_every: 10\n", data);
    CHECK(pruned->activeVoxels() < full->activeVoxels());
    CHECK(pruned->memoryBytes() < full->memoryBytes());
    REQUIRE(pruned->mesh()->triangles.size() > 10000);
}

TEST_CASE("tsdf map: its configuration is checked", "[maps][tsdf]") {
    REQUIRE_THROWS_WITH(
        mapRegistry().create(ConfigNode::parse("type: tsdf\nweighting: cubic\n", "map.yaml")),
        Catch::Contains("map.yaml:2") && Catch::Contains("linear"));
    REQUIRE_THROWS_WITH(
        mapRegistry().create(ConfigNode::parse("type: tsdf\ntruncation: 0.3\n", "map.yaml")),
        Catch::Contains("truncation") && Catch::Contains(">= 1 voxel"));
    const YAML::Node resolved = mapRegistry().resolve(ConfigNode::parse("type: tsdf\n"));
    CHECK(resolved["voxel_size"].as<double>() == 0.1);
    CHECK(resolved["truncation"].as<double>() == 3.0);
}
