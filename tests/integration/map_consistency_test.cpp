// evaluate consistency: on a simulated drive the true poses build the crispest map; a 1 %
// scale error, or 0.1 deg of yaw drift a frame, builds a measurably blurrier one; a folder of
// scans without poses is one clear error naming it; the CLI prints and writes the figures.

#include <cmath>
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/scan_source.hpp"
#include "io/trajectory_io.hpp"
#include "pipelines/evaluation/scan_map_consistency.hpp"
#include "support/test_data.hpp"

using namespace lidarmesh;
using lidarmesh::test::runCli;
using lidarmesh::test::scratchDir;
namespace fs = std::filesystem;

namespace {

// The trajectory with each frame's motion scaled, and turned by `yaw_deg` more about z.
Trajectory perturbed(const Trajectory& truth, double scale, double yaw_deg) {
    Trajectory out;
    out.poses.push_back(truth.poses.front());
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (std::size_t i = 1; i < truth.poses.size(); ++i) {
        const SE3 step = truth.poses[i - 1].inverse() * truth.poses[i];
        out.poses.push_back(out.poses.back() *
                            SE3(turn * step.rotation(), scale * step.translation()));
    }
    return out;
}

}  // namespace

TEST_CASE("map consistency: the true poses score best, scale and yaw drift score worse",
          "[eval][consistency]") {
    const auto dir = scratchDir("consistency");
    std::string out;
    REQUIRE(runCli("simulate --world city --frames 12 --seed 3 --out " + (dir / "data").string(),
                   &out) == 0);
    const auto source = openScanSource((dir / "data").string(), "00");
    REQUIRE(source->groundTruth());
    const Trajectory& truth = *source->groundTruth();
    auto score = [&](const Trajectory& poses, const std::string& name) {
        const fs::path file = dir / (name + ".txt");
        writeKittiPoses(file.string(), poses);
        ScanMapConsistencyOptions o;
        o.data = (dir / "data").string();
        o.sequence = "00";
        o.poses = file.string();
        o.config.samples = 50000;
        return evaluateScanMapConsistency(o);
    };
    const ConsistencyMetrics best = score(truth, "truth");
    const ConsistencyMetrics scaled = score(perturbed(truth, 1.01, 0.0), "scale");
    const ConsistencyMetrics yawed = score(perturbed(truth, 1.0, 0.1), "yaw");
    INFO("entropy " << best.mean_map_entropy << " " << scaled.mean_map_entropy << " "
                    << yawed.mean_map_entropy << "; plane variance " << best.mean_plane_variance
                    << " " << scaled.mean_plane_variance << " " << yawed.mean_plane_variance);
    CHECK(best.evaluated_points > 10000);
    // Measurably: by more than the spread of a repeated evaluation (which is 0: it is
    // deterministic) and by a margin a table can show.
    CHECK(scaled.mean_map_entropy > best.mean_map_entropy + 0.01);
    CHECK(yawed.mean_map_entropy > best.mean_map_entropy + 0.01);
    CHECK(scaled.mean_plane_variance > best.mean_plane_variance);
    CHECK(yawed.mean_plane_variance > best.mean_plane_variance);
    CHECK(score(truth, "again").mean_map_entropy == best.mean_map_entropy);
    // Without --poses the data's own ground truth is used: the same map, the same figure.
    ScanMapConsistencyOptions own;
    own.data = (dir / "data").string();
    own.sequence = "00";
    own.config.samples = 50000;
    CHECK(evaluateScanMapConsistency(own).mean_map_entropy ==
          Approx(best.mean_map_entropy).epsilon(1e-9));

    // The CLI, with a pose count that does not match, and its JSON.
    CHECK(runCli("evaluate consistency --data " + (dir / "data").string() +
                     " --sequence 00 --frames 0:5 --poses " + (dir / "truth.txt").string(),
                 &out) == 1);
    CHECK_THAT(out, Catch::Contains("truth.txt") && Catch::Contains("12 poses for the 5 frames"));
    REQUIRE(runCli("evaluate consistency --data " + (dir / "data").string() +
                       " --sequence 00 --samples 20000 --json " + (dir / "c.json").string(),
                   &out) == 0);
    CHECK_THAT(out, Catch::Contains("mean map entropy"));
    const auto j = nlohmann::json::parse(std::ifstream(dir / "c.json"));
    CHECK(j["evaluated_points"].get<int>() > 1000);
}

TEST_CASE("map consistency: a folder of scans without poses is a clear error",
          "[eval][consistency][errors]") {
    const auto dir = scratchDir("consistency_no_poses");
    std::string out;
    REQUIRE(runCli("simulate --world city --frames 2 --seed 3 --out " + (dir / "data").string(),
                   &out) == 0);
    // The scans alone, as a plain folder.
    const fs::path scans = dir / "scans";
    fs::create_directories(scans);
    for (const auto& e : fs::directory_iterator(dir / "data" / "sequences" / "00" / "velodyne")) {
        fs::copy_file(e.path(), scans / e.path().filename());
    }
    CHECK(runCli("evaluate consistency --data " + scans.string(), &out) == 1);
    CHECK_THAT(out, Catch::Contains(scans.string()) && Catch::Contains("has no poses") &&
                        Catch::Contains("--poses"));
}
