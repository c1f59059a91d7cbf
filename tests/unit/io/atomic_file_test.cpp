// AtomicFile: a result appears complete or not at all.
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "io/atomic_file.hpp"
#include "io/trajectory_io.hpp"
#include "support/test_data.hpp"
#include "unit/io/io_test_support.hpp"

namespace fs = std::filesystem;
using namespace lidarmesh;

namespace {
std::string contents(const fs::path& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

TEST_CASE("io: AtomicFile leaves nothing when the writer throws", "[io][atomic]") {
    const fs::path path = test::scratchDir("io_atomic_throw") / "result.txt";
    try {
        AtomicFile file(path.string());
        file.stream() << "half of a result";
        CHECK(fs::exists(path.string() + ".tmp"));
        throw std::runtime_error("writer failed mid-way");
    } catch (const std::runtime_error&) {
    }
    CHECK_FALSE(fs::exists(path));
    CHECK_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST_CASE("io: AtomicFile keeps the previous file until commit", "[io][atomic]") {
    const fs::path path = test::scratchDir("io_atomic_keep") / "result.txt";
    test::writeText(path, "old");
    {
        AtomicFile file(path.string());
        file.stream() << "new";
        CHECK(contents(path) == "old");
        // Not committed: the old result survives.
    }
    CHECK(contents(path) == "old");
    {
        AtomicFile file(path.string());
        file.stream() << "new";
        file.commit();
    }
    CHECK(contents(path) == "new");
    CHECK_FALSE(fs::exists(path.string() + ".tmp"));
}

TEST_CASE("io: a failed pose write leaves the previous file intact", "[io][atomic]") {
    const fs::path path = test::scratchDir("io_atomic_poses") / "poses.txt";
    test::writeText(path, "previous\n");
    // The writer creates path.tmp; a folder in its way makes that fail.
    fs::create_directories(path.string() + ".tmp");
    REQUIRE_DATA_ERROR(writeKittiPoses(path.string(), Trajectory{{SE3()}, {}}),
                       Catch::Contains(path.string()) && Catch::Contains("cannot create"));
    CHECK(contents(path) == "previous\n");
}

TEST_CASE("io: a full disk is a DataError naming the file and ENOSPC, the old file kept",
          "[io][atomic][badinput]") {
    const fs::path path = test::scratchDir("io_atomic_full") / "poses.txt";
    test::writeText(path, "previous\n");
    Trajectory many;
    many.poses.resize(10000);  // more than any stream buffer holds
    // Every write to /dev/full fails with ENOSPC, as on a full disk. The failed writer removes
    // its temporary, so each attempt gets the link anew.
    const auto writeToFullDisk = [&] {
        fs::remove(path.string() + ".tmp");
        fs::create_symlink("/dev/full", path.string() + ".tmp");
        writeKittiPoses(path.string(), many);
    };
    REQUIRE_DATA_ERROR(writeToFullDisk(),
                       Catch::Contains(path.string() + ": cannot write it: No space left on "
                                                       "device (the disk is full"));
    CHECK(contents(path) == "previous\n");
}
