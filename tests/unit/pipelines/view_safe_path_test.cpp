// `lidarmesh view` serves only files under its folder (pipelines/view/safe_path.hpp): "..",
// absolute paths, encoded "..", NUL and symlinks out of the folder are refused; files inside,
// and symlinks that stay inside, are served.

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "pipelines/view/safe_path.hpp"
#include "pipelines/view/view_folder.hpp"
#include "support/test_data.hpp"

namespace fs = std::filesystem;
using lidarmesh::view::percentDecode;
using lidarmesh::view::resolveInside;

namespace {

void touch(const fs::path& file) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << "x\n";
}

}  // namespace

TEST_CASE("view resolver: files inside the folder are found, canonical", "[view]") {
    const fs::path dir = lidarmesh::test::scratchDir("view_resolver_inside");
    const fs::path root = fs::canonical(dir / ".." / dir.filename());
    touch(root / "run/poses.txt");
    touch(root / "run/mesh tiles/index.csv");
    CHECK(resolveInside(root, "run/poses.txt") == root / "run/poses.txt");
    CHECK(resolveInside(root, "run//./poses.txt") == root / "run/poses.txt");
    CHECK(resolveInside(root, "run/mesh%20tiles/index.csv") == root / "run/mesh tiles/index.csv");
    CHECK(resolveInside(root, "run") == root / "run");
    CHECK_FALSE(resolveInside(root, "run/missing.txt"));
    CHECK_FALSE(resolveInside(root, ""));
}

TEST_CASE("view resolver: '..', absolute paths and encoded '..' are refused", "[view]") {
    const fs::path root = fs::canonical(lidarmesh::test::scratchDir("view_resolver_dotdot"));
    touch(root / "a/poses.txt");
    touch(root.parent_path() / "view_outside_secret.txt");
    for (const char* request :
         {"../view_outside_secret.txt", "a/../../view_outside_secret.txt", "a/../poses.txt", "..",
          "/etc/passwd", "//etc/passwd", "%2e%2e/view_outside_secret.txt",
          "%2E%2E%2fview_outside_secret.txt", "a/%2e%2e/%2e%2e/view_outside_secret.txt",
          "%252e%252e/view_outside_secret.txt", "%2fetc%2fpasswd", "a\\..\\..\\x",
          "a/poses.txt%00.png", "%", "%zz", "a/%2"}) {
        INFO(request);
        CHECK_FALSE(resolveInside(root, request));
    }
    fs::remove(root.parent_path() / "view_outside_secret.txt");
}

TEST_CASE("view resolver: a symlink out of the folder is refused, one inside is followed",
          "[view]") {
    const fs::path base = fs::canonical(lidarmesh::test::scratchDir("view_resolver_symlink"));
    const fs::path root = base / "served", outside = base / "outside";
    touch(root / "run/poses.txt");
    touch(outside / "secret.txt");
    fs::create_symlink(outside / "secret.txt", root / "run/link_out.txt");
    fs::create_directory_symlink(outside, root / "run/dir_out");
    fs::create_symlink(root / "run/poses.txt", root / "run/link_in.txt");
    CHECK_FALSE(resolveInside(root, "run/link_out.txt"));
    CHECK_FALSE(resolveInside(root, "run/dir_out/secret.txt"));
    CHECK_FALSE(resolveInside(root, "run/dir_out"));
    CHECK(resolveInside(root, "run/link_in.txt") == root / "run/poses.txt");
    // A sibling whose name starts with the folder's is not inside it.
    touch(base / "served_twin/x.txt");
    fs::create_symlink(base / "served_twin/x.txt", root / "twin.txt");
    CHECK_FALSE(resolveInside(root, "twin.txt"));
}

TEST_CASE("view resolver: percent decoding", "[view]") {
    CHECK(percentDecode("a%20b%2Fc") == std::string("a b/c"));
    CHECK(percentDecode("%2e%2E") == std::string(".."));
    CHECK_FALSE(percentDecode("%"));
    CHECK_FALSE(percentDecode("%4"));
    CHECK_FALSE(percentDecode("%g0"));
    CHECK_FALSE(percentDecode("a%00b"));
}

TEST_CASE("view folder: a run, an experiment, or one clear ConfigError", "[view]") {
    const fs::path base = fs::canonical(lidarmesh::test::scratchDir("view_folder_kinds"));
    touch(base / "live/poses.txt.partial");
    touch(base / "exp/city/realtime/run.json");
    touch(base / "exp/city/puma/poses.txt");
    touch(base / "exp/summary.json");
    touch(base / "empty/notes.txt");
    const auto live = lidarmesh::view::discoverViewFolder((base / "live").string());
    CHECK(live.kind == lidarmesh::view::FolderKind::Run);
    const auto exp = lidarmesh::view::discoverViewFolder((base / "exp").string());
    CHECK(exp.kind == lidarmesh::view::FolderKind::Experiment);
    CHECK(exp.runs == std::vector<std::string>{"city/puma", "city/realtime"});
    CHECK_THROWS_AS(lidarmesh::view::discoverViewFolder((base / "empty").string()),
                    lidarmesh::ConfigError);
    CHECK_THROWS_WITH(lidarmesh::view::discoverViewFolder((base / "empty").string()),
                      Catch::Contains("neither a run folder"));
    CHECK_THROWS_AS(lidarmesh::view::discoverViewFolder((base / "nothing").string()),
                    lidarmesh::ConfigError);
}
