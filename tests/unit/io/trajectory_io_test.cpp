// KITTI and TUM pose files: write -> read is lossless, and the format is detected.
#include <filesystem>
#include <random>

#include <catch2/catch.hpp>

#include "io/trajectory_io.hpp"
#include "support/test_data.hpp"
#include "unit/io/io_test_support.hpp"

namespace fs = std::filesystem;
using namespace lidarmesh;

namespace {

// Poses a km-scale drive could have: translations up to 2 km, arbitrary rotations.
Trajectory randomTrajectory(std::size_t n) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> t(-2000.0, 2000.0), r(-3.0, 3.0);
    Trajectory traj;
    for (std::size_t i = 0; i < n; ++i) {
        Vector6d xi;
        xi << t(rng), t(rng), t(rng), r(rng), r(rng), r(rng);
        traj.poses.push_back(SE3::exp(xi));
        traj.stamps.push_back(1317384506.40 + 0.1037 * static_cast<double>(i));
    }
    return traj;
}

double maxDifference(const Trajectory& a, const Trajectory& b) {
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        worst = std::max(worst, (a.poses[i].matrix() - b.poses[i].matrix()).cwiseAbs().maxCoeff());
    }
    return worst;
}

}  // namespace

TEST_CASE("io: KITTI poses round-trip to 1e-9", "[io][poses][roundtrip]") {
    const std::string path = (test::scratchDir("io_kitti_poses") / "poses.txt").string();
    const Trajectory traj = randomTrajectory(50);
    writeKittiPoses(path, traj);
    const Trajectory back = readKittiPoses(path);
    REQUIRE(back.size() == 50);
    CHECK(maxDifference(traj, back) < 1e-9);
    CHECK(back.stamps.empty());
    CHECK(readPoses(path).size() == 50);  // detected as KITTI
}

TEST_CASE("io: TUM poses round-trip to 1e-9 with stamps", "[io][poses][roundtrip]") {
    const std::string path = (test::scratchDir("io_tum_poses") / "poses.tum").string();
    const Trajectory traj = randomTrajectory(50);
    writeTumPoses(path, traj);
    for (const Trajectory& back : {readTumPoses(path), readPoses(path)}) {
        REQUIRE(back.size() == 50);
        CHECK(maxDifference(traj, back) < 1e-9);
        REQUIRE(back.stamps.size() == 50);
        CHECK(std::abs(back.stamps[49] - traj.stamps[49]) < 1e-9);
    }
}

TEST_CASE("io: TUM files with comments and unnormalised quaternions are read", "[io][poses]") {
    const std::string path = (test::scratchDir("io_tum_comments") / "gt.txt").string();
    test::writeText(path, "# timestamp tx ty tz qx qy qz qw\n0.5 1 2 3 0 0 0 2\n\n");
    const Trajectory traj = readPoses(path);
    REQUIRE(traj.size() == 1);
    CHECK(traj.stamps[0] == 0.5);
    CHECK(traj.poses[0].rotation().isApprox(Eigen::Matrix3d::Identity()));
    CHECK(traj.poses[0].translation() == Eigen::Vector3d(1, 2, 3));
}

TEST_CASE("io: pose files of neither format are refused", "[io][poses][errors]") {
    const fs::path dir = test::scratchDir("io_bad_poses");
    test::writeText(dir / "seven.txt", "1 2 3 4 5 6 7\n");
    REQUIRE_DATA_ERROR(readPoses((dir / "seven.txt").string()),
                       Catch::Contains("seven.txt:1") && Catch::Contains("7 numbers") &&
                           Catch::Contains("12 (KITTI") && Catch::Contains("8 (TUM"));
    test::writeText(dir / "zero_q.txt", "0 1 2 3 0 0 0 0\n");
    REQUIRE_DATA_ERROR(readTumPoses((dir / "zero_q.txt").string()),
                       Catch::Contains("zero_q.txt:1") && Catch::Contains("quaternion is zero"));
    test::writeText(dir / "empty.txt", "\n# nothing\n");
    REQUIRE_DATA_ERROR(readPoses((dir / "empty.txt").string()), Catch::Contains("no poses"));
}

TEST_CASE("io: NaN or Inf in a pose, and a folder given as a pose file, are refused",
          "[io][poses][errors][badinput]") {
    const fs::path dir = test::scratchDir("io_nan_poses");
    // from_chars reads "nan" and "inf"; a pose with them made every metric NaN, with exit 0.
    test::writeText(dir / "nan.txt", "1 0 0 0 0 1 0 0 0 0 1 0\nnan 0 0 1 0 1 0 0 0 0 1 0\n");
    REQUIRE_DATA_ERROR(readPoses((dir / "nan.txt").string()),
                       Catch::Contains("nan.txt:2: 'nan' is not a finite number"));
    test::writeText(dir / "inf.txt", "0 1 2 -inf 0 0 0 1\n");
    REQUIRE_DATA_ERROR(readTumPoses((dir / "inf.txt").string()),
                       Catch::Contains("inf.txt:1: '-inf' is not a finite number"));
    REQUIRE_DATA_ERROR(readPoses(dir.string()),
                       Catch::Contains(dir.string() + ": a folder; expected a text file"));
    // Bytes that are not text are shown escaped, not written to the terminal as they are.
    test::writeText(dir / "binary.txt", "\xff\xfe\x01 2 3\n");
    REQUIRE_DATA_ERROR(readPoses((dir / "binary.txt").string()),
                       Catch::Contains("binary.txt:1: '\\xff\\xfe\\x01' is not a number"));
}
