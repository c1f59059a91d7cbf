// `lidarmesh view`'s refusals, before it listens: a folder that is neither a run nor an
// experiment, a missing folder and a bad port are each one line and exit 2 (the browser test,
// tests/browser/view_browser_test.mjs, covers what it serves).

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "support/test_data.hpp"

using lidarmesh::test::runCli;
using lidarmesh::test::scratchDir;
namespace fs = std::filesystem;

TEST_CASE("view: a folder that is not a run or an experiment is one line, exit 2", "[cli][view]") {
    const fs::path dir = scratchDir("cli_view_refusals");
    fs::create_directories(dir / "data" / "velodyne");
    std::ofstream(dir / "data" / "notes.txt") << "not a run\n";
    std::string out;
    CHECK(runCli("view " + (dir / "data").string() + " --port 0", &out) == 2);
    CHECK_THAT(out, Catch::Contains("neither a run folder") && Catch::Contains("data"));
    CHECK(runCli("view " + (dir / "missing").string() + " --port 0", &out) == 2);
    CHECK_THAT(out, Catch::Contains("is not a folder"));
    fs::create_directories(dir / "run");
    std::ofstream(dir / "run" / "poses.txt.partial") << "";
    CHECK(runCli("view " + (dir / "run").string() + " --port 70000", &out) == 2);
    CHECK_THAT(out, Catch::Contains("--port"));
}
