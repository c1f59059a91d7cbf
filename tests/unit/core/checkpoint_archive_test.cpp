// The checkpoint archive of lidarmesh run --resume: values come back bit for bit, and a
// truncated, corrupt or misread checkpoint is a DataError naming the file, never garbage. A
// voxel map saved and loaded mid-way continues exactly as the original (cell order after
// removals, searches, memory figures).

#include <catch2/catch.hpp>

#include <random>

#include "core/checkpoint_archive.hpp"
#include "core/error.hpp"
#include "core/voxel_hash_map.hpp"

using namespace lidarmesh;

namespace {

std::vector<Eigen::Vector3d> randomPoints(std::mt19937& rng, std::size_t n, double half,
                                          const Eigen::Vector3d& centre) {
    std::uniform_real_distribution<double> u(-half, half);
    std::vector<Eigen::Vector3d> points(n);
    for (auto& p : points) p = centre + Eigen::Vector3d(u(rng), u(rng), u(rng));
    return points;
}

void requireSameCloud(const PointCloud& a, const PointCloud& b) {
    REQUIRE(a.points.size() == b.points.size());
    REQUIRE(a.normals.size() == b.normals.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) REQUIRE(a.points[i] == b.points[i]);
    for (std::size_t i = 0; i < a.normals.size(); ++i) REQUIRE(a.normals[i] == b.normals[i]);
}

}  // namespace

TEST_CASE("Checkpoint archive: values round-trip exactly", "[core][checkpoint]") {
    CheckpointWriter out;
    out.section("a");
    out.u64(42);
    out.f64(0.1 + 0.2);
    out.string("line one\nline two");
    const SE3 pose = SE3::exp((Vector6d() << 1.5, -2.25, 0.125, 0.3, -0.2, 0.1).finished());
    out.se3(pose);
    Scan scan;
    scan.points = {{1, 2, 3}, {4, 5, 6.000000000001}};
    scan.normals = {{0, 0, 1}, {1, 0, 0}};
    scan.times = {0.0, 0.05};
    scan.origin = {0.1, 0.2, 0.3};
    scan.non_finite_dropped = 7;
    out.scan(scan);

    CheckpointReader in(out.file(), "test.bin");
    in.section("a");
    CHECK(in.u64() == 42);
    CHECK(in.f64() == 0.1 + 0.2);
    CHECK(in.string() == "line one\nline two");
    const SE3 back = in.se3();
    CHECK(back.rotation() == pose.rotation());
    CHECK(back.translation() == pose.translation());
    const Scan s = in.scan();
    CHECK(s.points == scan.points);
    CHECK(s.normals == scan.normals);
    CHECK(s.times == scan.times);
    CHECK(s.origin == scan.origin);
    CHECK(s.non_finite_dropped == 7);
    CHECK(in.atEnd());
    CHECK_THROWS_AS(in.u64(), DataError);  // nothing left
}

TEST_CASE("Checkpoint archive: truncated, corrupt or misread files are DataErrors",
          "[core][checkpoint]") {
    CheckpointWriter out;
    out.section("map");
    out.podVector(std::vector<double>(1000, 1.0));
    const std::string file = out.file();

    auto message = [](const std::string& bytes) {
        try {
            CheckpointReader in(bytes, "ckpt/state.bin");
            in.section("poses");
        } catch (const DataError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK_THAT(message(file.substr(0, file.size() / 2)),
               Catch::Contains("ckpt/state.bin") && Catch::Contains("truncated"));
    std::string corrupt = file;
    corrupt[corrupt.size() / 2] ^= 0x10;
    CHECK_THAT(message(corrupt), Catch::Contains("checksum"));
    CHECK_THAT(message("not a checkpoint at all, but long enough"), Catch::Contains("LMCKPT"));
    CHECK_THAT(message(file), Catch::Contains("expected section 'poses', found 'map'"));
    CHECK_THAT(message(""), Catch::Contains("LMCKPT"));

    // A count larger than the bytes left is refused before anything is allocated.
    CheckpointWriter lying;
    lying.u64(std::uint64_t{1} << 60);
    CheckpointReader in(lying.file(), "lying.bin");
    CHECK_THROWS_WITH(in.podVector<double>(), Catch::Contains("exceeds the bytes left"));
}

TEST_CASE("VoxelHashMap saved mid-way continues exactly as the original",
          "[core][checkpoint][voxel]") {
    std::mt19937 rng(3);
    VoxelHashMap original(0.5, 5);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    auto step = [&](VoxelHashMap& map, std::mt19937& r, const Eigen::Vector3d& c) {
        const auto points = randomPoints(r, 3000, 6.0, c);
        std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d::UnitZ());
        map.insert(points, normals);
        map.removeFartherThan(c, 8.0);
    };
    for (int i = 0; i < 6; ++i, centre.x() += 2.0) step(original, rng, centre);

    CheckpointWriter out;
    original.save(out);
    VoxelHashMap loaded(0.5, 5);
    CheckpointReader in(out.file(), "voxels.bin");
    loaded.load(in);
    CHECK(in.atEnd());
    CHECK(loaded.memoryBytes() == original.memoryBytes());
    requireSameCloud(loaded.toCloud(), original.toCloud());

    // Both continue with the same scans: removals move cells, bricks and table entries.
    std::mt19937 rng_a = rng, rng_b = rng;
    for (int i = 0; i < 6; ++i, centre.x() += 2.0) {
        step(original, rng_a, centre);
        step(loaded, rng_b, centre);
        CHECK(loaded.memoryBytes() == original.memoryBytes());
    }
    requireSameCloud(loaded.toCloud(), original.toCloud());
    const auto queries = randomPoints(rng, 500, 7.0, centre);
    for (const auto& q : queries) {
        VoxelHashMap::Neighbor a, b;
        const bool fa = original.nearest(q, 1.0, a), fb = loaded.nearest(q, 1.0, b);
        REQUIRE(fa == fb);
        if (fa) REQUIRE(a.point == b.point);
    }

    VoxelHashMap other(0.25, 5);
    CheckpointReader again(out.file(), "voxels.bin");
    CHECK_THROWS_WITH(other.load(again), Catch::Contains("voxels"));
}
