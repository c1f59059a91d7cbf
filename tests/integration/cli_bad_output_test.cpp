// Where a run's results cannot be written (a full disk, the file size limit, a read-only
// folder): one line naming the file and the reason, exit 1, and an earlier complete run in the
// same folder left exactly as it was. modules/io/README.md, "Bad input inventory", lists what
// each bad input gets.

#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include <sys/wait.h>

#include "support/test_data.hpp"

using lidarmesh::test::readTree;
using lidarmesh::test::runCli;
using lidarmesh::test::scratchDir;
using lidarmesh::test::shippedConfig;
namespace fs = std::filesystem;

namespace {

// runCli under a shell's file size limit (`ulimit -f blocks`).
int runCliWithFileLimit(int blocks, const std::string& args, std::string* output) {
    const std::string cmd =
        "ulimit -f " + std::to_string(blocks) + "; exec " LIDARMESH_CLI " " + args + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return -1;
    std::array<char, 4096> buf{};
    output->clear();
    while (fgets(buf.data(), buf.size(), pipe)) *output += buf.data();
    const int status = pclose(pipe);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::size_t lines(const std::string& text) {
    std::size_t n = 0;
    for (const char c : text) n += c == '\n';
    return n;
}

}  // namespace

TEST_CASE("A rerun that cannot write its results leaves the earlier run's folder as it was",
          "[cli][sim][badinput]") {
    const auto dir = scratchDir("cli_file_limit");
    std::string out;
    REQUIRE(runCli("simulate --world city --frames 4 --seed 3 --no-ground-truth --out " +
                       (dir / "data").string(),
                   &out) == 0);
    const fs::path res = dir / "res";
    const std::string data = " --data " + (dir / "data").string() + " --sequence 00 --out ";
    REQUIRE(runCli("run --config " + shippedConfig("frame_to_map.yaml") + data + res.string(),
                   &out) == 0);
    const auto before = readTree(res);
    REQUIRE(before.count("map.ply"));
    REQUIRE(before.at("map.ply").size() > 1000000);
    // Another configuration, and files limited to 200-400 KB (512- or 1024-byte blocks, by the
    // shell): the per-frame files fit, map.ply does not. Without SIGXFSZ ignored the process
    // died of it, with no message; config.yaml was replaced at the start of the run.
    const fs::path other = dir / "finer.yaml";
    std::ofstream(other) << "base: " << shippedConfig("frame_to_map.yaml")
                         << "\nmap: {voxel_size: 0.2}\n";
    const int code =
        runCliWithFileLimit(400, "run --config " + other.string() + data + res.string(), &out);
    INFO(out);
    CHECK(code == 1);
    CHECK(lines(out) == 1);
    CHECK_THAT(out, Catch::Contains((res / "map.ply").string()) &&
                        Catch::Contains("File too large") && Catch::Contains("ulimit -f"));
    std::map<std::string, std::string> after;
    for (const auto& [name, bytes] : readTree(res)) {
        // What the failed run had written stays beside, under names no reader takes for results
        // (files and folders named .partial).
        if (name.find(".partial") != std::string::npos) continue;
        CHECK(fs::path(name).extension() != ".tmp");
        after[name] = bytes;
    }
    CHECK(after == before);
}

TEST_CASE("A usage error is one line", "[cli][badinput]") {
    std::string out;
    CHECK(runCli("run --config /nonexistent/x.yaml --data /tmp", &out) == 2);
    CHECK(lines(out) == 1);
    CHECK_THAT(out, Catch::StartsWith("lidarmesh: usage error: --config: File does not exist: "
                                      "/nonexistent/x.yaml"));
}
