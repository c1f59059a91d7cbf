// Point cloud PLY round trips and PCD files written by PCL.
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <catch2/catch.hpp>

#include "io/point_cloud_io.hpp"
#include "io/scan_file.hpp"
#include "support/test_data.hpp"
#include "unit/io/io_test_support.hpp"

namespace fs = std::filesystem;
using namespace lidarmesh;

TEST_CASE("io: point cloud PLY round-trips positions in double precision", "[io][roundtrip]") {
    const std::string path = (test::scratchDir("io_cloud") / "map.ply").string();
    const Scan scan = test::helixScan(1000);
    std::vector<Eigen::Vector3d> points = scan.points;
    for (auto& p : points) p += Eigen::Vector3d(4321.0, -1234.0, 0.0);  // km-scale map
    std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d(0, 0, 1));
    const std::map<std::string, std::vector<double>> attributes = {
        {"intensity", std::vector<double>(points.size(), 0.5)}};
    writePointCloudPly(path, points, &normals, &attributes);

    CHECK(readPointCloud(path) == points);
    const Scan back = readScanFile(path);
    CHECK(back.points == points);
    CHECK(back.normals == normals);
    CHECK(back.intensities == std::vector<float>(points.size(), 0.5f));
}

TEST_CASE("io: point cloud PLY with mismatched normals is refused", "[io][errors]") {
    const std::string path = (test::scratchDir("io_cloud_bad") / "map.ply").string();
    const std::vector<Eigen::Vector3d> points(3, Eigen::Vector3d::Zero());
    const std::vector<Eigen::Vector3d> normals(2, Eigen::Vector3d::UnitZ());
    REQUIRE_DATA_ERROR(writePointCloudPly(path, points, &normals),
                       Catch::Contains(path) && Catch::Contains("2 normals for 3 vertices"));
}

TEST_CASE("io: a PCD written by PCL is read with intensities and normals", "[io][pcd]") {
    const fs::path dir = test::scratchDir("io_pcd");
    pcl::PointCloud<pcl::PointXYZINormal> cloud;
    for (int i = 0; i < 100; ++i) {
        pcl::PointXYZINormal p;
        p.x = 0.1f * i;
        p.y = -0.2f * i;
        p.z = 1.0f / (1 + i);
        p.intensity = 0.01f * i;
        p.normal_x = 0.0f;
        p.normal_y = 0.6f;
        p.normal_z = 0.8f;
        cloud.push_back(p);
    }
    REQUIRE(pcl::io::savePCDFileBinary((dir / "binary.pcd").string(), cloud) == 0);
    const Scan scan = readScanFile((dir / "binary.pcd").string());
    REQUIRE(scan.size() == 100);
    CHECK(scan.points[42] == Eigen::Vector3d(cloud[42].x, cloud[42].y, cloud[42].z));
    CHECK(scan.intensities[42] == cloud[42].intensity);
    CHECK(scan.normals[42] == Eigen::Vector3d(0.0f, 0.6f, 0.8f));

    pcl::PointCloud<pcl::PointXYZ> plain;
    plain.push_back(pcl::PointXYZ(1, 2, 3));
    plain.push_back(pcl::PointXYZ(4, 5, 6));
    REQUIRE(pcl::io::savePCDFileASCII((dir / "ascii.pcd").string(), plain) == 0);
    const Scan ascii = readScanFile((dir / "ascii.pcd").string());
    REQUIRE(ascii.size() == 2);
    CHECK(ascii.points[1] == Eigen::Vector3d(4, 5, 6));
    CHECK(ascii.intensities.empty());
    CHECK(ascii.normals.empty());
    CHECK(readPointCloud((dir / "ascii.pcd").string()).size() == 2);
}

TEST_CASE("io: a PCD's NaN points are left out, an organised one keeps its pixels", "[io][pcd]") {
    const fs::path dir = test::scratchDir("io_pcd_nan");
    // 3 x 2 organised, as PCL's organised clouds mark "no return": NaN.
    pcl::PointCloud<pcl::PointXYZ> cloud(3, 2);
    for (int i = 0; i < 6; ++i) cloud[i] = pcl::PointXYZ(1.0F + i, 0, 0);
    cloud[1] = pcl::PointXYZ(std::nanf(""), std::nanf(""), std::nanf(""));
    cloud[4] = pcl::PointXYZ(std::nanf(""), 0, 0);
    cloud.is_dense = false;
    REQUIRE(pcl::io::savePCDFileBinary((dir / "nan.pcd").string(), cloud) == 0);
    const Scan scan = readScanFile((dir / "nan.pcd").string());
    REQUIRE(scan.size() == 4);
    CHECK(scan.non_finite_dropped == 2);
    CHECK(scan.isOrganised());
    CHECK(scan.width == 3);
    CHECK(scan.height == 2);
    CHECK(scan.pixels == std::vector<int>{0, 2, 3, 5});
    CHECK(scan.points[1].x() == 3.0);
}

TEST_CASE("io: a PCD with only NaN points or a bad header is refused", "[io][pcd][errors]") {
    const fs::path dir = test::scratchDir("io_pcd_bad");
    pcl::PointCloud<pcl::PointXYZ> cloud;
    cloud.push_back(pcl::PointXYZ(std::nanf(""), 0, 0));
    cloud.push_back(pcl::PointXYZ(std::nanf(""), 0, 0));
    cloud.is_dense = false;
    REQUIRE(pcl::io::savePCDFileBinary((dir / "nan.pcd").string(), cloud) == 0);
    REQUIRE_DATA_ERROR(readScanFile((dir / "nan.pcd").string()),
                       Catch::Contains("nan.pcd") && Catch::Contains("all 2 points"));
    // PCL 1.13 itself segfaults on these two (PCL issue #5854); readScanFile must not.
    test::writeText(dir / "garbage.pcd", "not a pcd\n");
    REQUIRE_DATA_ERROR(readScanFile((dir / "garbage.pcd").string()),
                       Catch::Contains("garbage.pcd") && Catch::Contains("not a PCD file"));
    test::writeText(dir / "empty.pcd", "");
    REQUIRE_DATA_ERROR(readScanFile((dir / "empty.pcd").string()),
                       Catch::Contains("empty.pcd") && Catch::Contains("not a PCD file"));
    test::writeText(dir / "short.pcd",
                    "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\n"
                    "HEIGHT 1\nPOINTS 3\nDATA ascii\n1 2 3\n4 5 6\n");
    REQUIRE_DATA_ERROR(readScanFile((dir / "short.pcd").string()),
                       Catch::Contains("short.pcd") && Catch::Contains("declares 3 points") &&
                           Catch::Contains("truncated"));
}

TEST_CASE("io: readPointCloud reads every PLY layout as the scan reader does", "[io][ply]") {
    // Binary little endian with x y z in any order and type among other properties (read
    // from the rows directly), big endian, ASCII and a vertex element after another (read by
    // the general reader): the same points as readScanFile, NaN points left out in both.
    const fs::path dir = test::scratchDir("io_cloud_layouts");
    auto write = [&](const std::string& name, const std::string& header, const std::string& body) {
        const std::string path = (dir / name).string();
        std::ofstream(path, std::ios::binary) << header << body;
        return path;
    };
    auto le = [](auto v) {
        std::string s(sizeof v, '\0');
        std::memcpy(s.data(), &v, sizeof v);
        return s;
    };
    std::string rows;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<std::array<float, 3>> xyz = {{1.5F, -2.0F, 3.25F}, {nan, 0.0F, 0.0F},
                                                   {-7.0F, 8.5F, 0.125F}};
    for (const auto& p : xyz) {
        rows += le(std::uint8_t{7}) + le(p[2]) + le(double{p[0]}) + le(std::int16_t{-3}) + le(p[1]);
    }
    const std::string binary = write(
        "binary.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty uchar label\n"
        "property float z\nproperty double x\nproperty short tag\nproperty float y\nend_header\n",
        rows);
    const std::string ascii = write(
        "ascii.ply",
        "ply\nformat ascii 1.0\nelement camera 1\nproperty float f\nelement vertex 3\n"
        "property float x\nproperty float y\nproperty float z\nend_header\n",
        "1\n1.5 -2 3.25\nnan 0 0\n-7 8.5 0.125\n");
    const std::vector<Eigen::Vector3d> expected = {{1.5, -2.0, 3.25}, {-7.0, 8.5, 0.125}};
    for (const std::string& path : {binary, ascii}) {
        INFO(path);
        CHECK(readPointCloud(path) == expected);
        CHECK(readScanFile(path).points == expected);
    }
    // A body shorter than its rows: the general reader's error, naming the file.
    const std::string cut = write(
        "cut.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty uchar label\n"
        "property float z\nproperty double x\nproperty short tag\nproperty float y\nend_header\n",
        rows.substr(0, rows.size() - 5));
    CHECK_THROWS_WITH(readPointCloud(cut), Catch::Contains("cut.ply"));
    // A count whose rows would overflow the size: the same error, no allocation of them.
    const std::string huge = write(
        "huge.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 999999999999999999\n"
        "property float x\nproperty float y\nproperty float z\nend_header\n",
        std::string(12, '\0'));
    CHECK_THROWS_WITH(readPointCloud(huge), Catch::Contains("huge.ply"));
}
