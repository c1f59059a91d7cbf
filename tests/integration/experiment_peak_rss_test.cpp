// A run's peak_rss_bytes is its own, whoever starts it. Linux carries getrusage's ru_maxrss
// across fork and execve, so a run started by a process that had grown large reported that
// process's peak; the runs measure VmHWM, which execve resets. Here the runs of the CI smoke
// experiment are started by this test process after it has touched 1 GiB, and each reports
// what the same run started alone reports.

#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipelines/experiment/experiment.hpp"
#include "support/test_data.hpp"

using lidarmesh::test::runCli;
using lidarmesh::test::scratchDir;
namespace fs = std::filesystem;

namespace {
nlohmann::json readJson(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}
std::string shellQuote(const std::string& s) {
    std::string out = "'";
    for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}
}  // namespace

TEST_CASE("a run started by the local experiment reports its own peak RSS, not its parent's",
          "[experiment]") {
    const fs::path root = scratchDir("experiment_peak_rss");
    const std::string file =
        std::string(LIDARMESH_SOURCE_DIR) + "/configs/experiments/ci_smoke.yaml";
    const fs::path run_dir = root / "first" / "ci_smoke" / "city12" / "point_to_plane";

    // The experiment's run folder (pipeline.yaml, the data), then the same run started alone
    // by this process while it is still small.
    std::string log;
    REQUIRE(runCli("experiment " + file + " --out " + (root / "first").string(), &log) == 0);
    const nlohmann::json first = readJson(run_dir / "run.json");
    const fs::path alone_dir = root / "alone";
    std::string command = first["command"].get<std::string>();
    const std::string out_flag = "-o " + run_dir.string();
    const auto at = command.find(out_flag);
    REQUIRE(at != std::string::npos);
    command.replace(at, out_flag.size(), "-o " + shellQuote(alone_dir.string()));
    command = command.substr(command.find(' ') + 1);  // without the executable
    INFO(command);
    REQUIRE(runCli(command, &log) == 0);
    const double alone = readJson(alone_dir / "run.json")["peak_rss_bytes"].get<double>();
    REQUIRE(alone > 0.0);

    // This process grows to 1 GiB touched, then starts the experiment's runs.
    constexpr std::size_t kBallast = std::size_t{1} << 30;  // above an ASan run's own peak
    std::vector<char> ballast(kBallast);
    std::memset(ballast.data(), 1, ballast.size());
    lidarmesh::ExperimentOptions options;
    options.file = file;
    options.out_root = (root / "second").string();
    options.executable = LIDARMESH_CLI;
    const lidarmesh::ExperimentReport report = lidarmesh::runExperiment(options);
    REQUIRE(report.failed == 0);
    REQUIRE(report.ran == 2);
    CHECK(ballast[kBallast / 2] == 1);  // still held while the runs ran
    const double started = readJson(root / "second" / "ci_smoke" / "city12" / "point_to_plane" /
                                    "run.json")["peak_rss_bytes"]
                               .get<double>();
    INFO("alone " << alone << " B, started by the experiment " << started << " B");
    CHECK(started < 0.5 * static_cast<double>(kBallast));
    CHECK(std::abs(started - alone) <= 0.1 * alone);
    fs::remove_all(root);
}
