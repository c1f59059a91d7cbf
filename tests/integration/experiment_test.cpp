// `lidarmesh experiment` as a user meets it: the CI-sized experiment runs both variants, a
// second invocation reuses the finished runs (their run.json untouched) and writes the same
// tables, --status and --tables-only read the run folders, and a bad override (or `slurm:`
// key) fails before anything runs, naming the key. The Slurm backend itself is tested on a
// real Slurm by tests/scripts/slurm_backend_test.py.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/test_data.hpp"

using lidarmesh::test::runCli;
using lidarmesh::test::scratchDir;
namespace fs = std::filesystem;

namespace {
std::string experiment(const std::string& name) {
    return std::string(LIDARMESH_SOURCE_DIR) + "/configs/experiments/" + name;
}
std::string readText(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
}  // namespace

TEST_CASE("the CI experiment runs, resumes without rerunning, and tabulates alike",
          "[experiment]") {
    const fs::path out = scratchDir("experiment_ci");
    const std::string cmd =
        "experiment " + experiment("ci_smoke.yaml") + " --workers 2 --out " + out.string();
    std::string log;
    REQUIRE(runCli(cmd, &log) == 0);
    INFO(log);
    CHECK(log.find("2 runs done, 0 reused") != std::string::npos);

    const fs::path dir = out / "ci_smoke";
    const std::vector<std::string> variants{"point_to_plane", "plane_to_plane"};
    std::vector<fs::file_time_type> stamps;
    for (const auto& v : variants) {
        const fs::path run = dir / "city12" / v;
        REQUIRE(fs::exists(run / "run.json"));
        CHECK(fs::exists(run / "poses.txt"));
        CHECK(fs::exists(run / "config.yaml"));
        CHECK(fs::exists(run / "map_metrics.json"));
        CHECK(fs::exists(run / "consistency.json"));
        CHECK(readText(run / "pipeline.yaml").find("type: " + v) != std::string::npos);
        stamps.push_back(fs::last_write_time(run / "run.json"));
    }

    // Both variants track the 12 frames (tens of metres of city): centimetres of ATE, and a
    // map that covers most of the observed surfaces.
    const auto summary = nlohmann::json::parse(readText(dir / "summary.json"));
    REQUIRE(summary["runs"].size() == 2);
    for (const auto& run : summary["runs"]) {
        INFO(run.dump());
        CHECK(fs::exists(dir / run["dir"].get<std::string>() / "run.json"));
        CHECK(run["metrics"]["ate_rmse_m"].get<double>() < 0.2);
        CHECK(run["metrics"]["fscore_percent"].get<double>() > 50.0);
        CHECK(run["metrics"]["map_bytes"].get<double>() > 0.0);
        // Mean map entropy of a crisp simulated city map: a few nats below zero.
        CHECK(run["metrics"]["mean_map_entropy"].get<double>() < -3.0);
    }
    const std::string md = readText(dir / "summary.md");
    const std::string csv = readText(dir / "summary.csv");
    const std::string tex = readText(dir / "summary.tex");
    CHECK(md.find("| city12 | point_to_plane |") != std::string::npos);
    CHECK(md.find("**") != std::string::npos);  // a best value per column
    CHECK(tex.find("\\textbf{") != std::string::npos);

    // Again: nothing reruns, the tables are the same bytes.
    REQUIRE(runCli(cmd, &log) == 0);
    CHECK(log.find("0 runs done, 2 reused") != std::string::npos);
    for (std::size_t i = 0; i < variants.size(); ++i) {
        CHECK(fs::last_write_time(dir / "city12" / variants[i] / "run.json") == stamps[i]);
    }
    CHECK(readText(dir / "summary.md") == md);
    CHECK(readText(dir / "summary.csv") == csv);
    CHECK(readText(dir / "summary.tex") == tex);

    // --status: every run done; --tables-only (what a Slurm backend's tables job runs) rewrites
    // the same bytes from the run folders.
    REQUIRE(runCli("experiment " + experiment("ci_smoke.yaml") + " --status --out " + out.string(),
                   &log) == 0);
    CHECK(log.find("done     city12/point_to_plane") != std::string::npos);
    CHECK(log.find("2 done, 0 running, 0 pending, 0 failed, 0 todo of 2 runs") !=
          std::string::npos);
    fs::remove(dir / "summary.md");
    REQUIRE(
        runCli("experiment " + experiment("ci_smoke.yaml") + " --tables-only --out " + out.string(),
               &log) == 0);
    CHECK(readText(dir / "summary.md") == md);

    // A run undone: --status says todo, --tables-only tabulates the other and names it.
    fs::remove(dir / "city12" / "plane_to_plane" / "run.json");
    REQUIRE(runCli("experiment " + experiment("ci_smoke.yaml") + " --status --out " + out.string(),
                   &log) == 0);
    CHECK(log.find("todo     city12/plane_to_plane") != std::string::npos);
    CHECK(
        runCli("experiment " + experiment("ci_smoke.yaml") + " --tables-only --out " + out.string(),
               &log) == 1);
    CHECK(log.find("1 of 2 runs are not done") != std::string::npos);
    CHECK(log.find("plane_to_plane: todo") != std::string::npos);
    fs::remove_all(out);
}

TEST_CASE("an experiment with a bad override key fails before running, naming the key",
          "[experiment]") {
    const fs::path out = scratchDir("experiment_bad");
    const fs::path file = out / "bad.yaml";
    std::ofstream(file) << "datasets:\n"
                           "  - {name: city, simulate: {world: city, frames: 3}}\n"
                           "base: "
                        << LIDARMESH_SOURCE_DIR
                        << "/configs/frame_to_map.yaml\n"
                           "variants:\n"
                           "  - {name: typo, overrides: {registration.metric.wieght: 2}}\n"
                           "metrics: [ate_rmse_m]\n";
    std::string log;
    CHECK(runCli("experiment " + file.string() + " --out " + (out / "results").string(), &log) ==
          2);
    INFO(log);
    CHECK(log.find("wieght") != std::string::npos);
    CHECK(log.find("typo") != std::string::npos);               // the variant
    CHECK_FALSE(fs::exists(out / "results" / "bad" / "data"));  // nothing simulated

    // An unknown key of the experiment itself names the file and the key.
    std::ofstream(file) << "datasets: []\nvarients: []\n";
    CHECK(runCli("experiment " + file.string() + " --out " + (out / "results").string(), &log) ==
          2);
    CHECK(log.find("varients") != std::string::npos);
    CHECK(log.find("bad.yaml") != std::string::npos);

    // So does an unknown key of its `slurm:` block.
    std::ofstream(file) << "datasets:\n"
                           "  - {name: city, simulate: {world: city, frames: 3}}\n"
                           "base: "
                        << LIDARMESH_SOURCE_DIR
                        << "/configs/frame_to_map.yaml\n"
                           "metrics: [ate_rmse_m]\n"
                           "slurm: {partition: cpu, cpus: 4}\n";
    CHECK(runCli("experiment " + file.string() + " --out " + (out / "results").string(), &log) ==
          2);
    CHECK(log.find("cpus") != std::string::npos);
    CHECK(log.find("bad.yaml") != std::string::npos);
    fs::remove_all(out);
}
