// The default outputs, pinned: the default city and rural road, and the city with motion
// distortion and traffic, write the bytes that `lidarmesh simulate` built from main at d8bee65
// wrote (FNV-1a hashes below, Debian 12 x86-64, gcc 12 and clang 14 alike but for the rural
// road, pinned for gcc only). Options added to the simulator since then
// (lidar.foliage_depth, lidar.foliage_pass, city.clutter) are off by default and, off, change
// none of these files; simulation.yaml, which lists every key, is not pinned.

#include <cstdint>
#include <map>
#include <string>

#include <catch2/catch.hpp>

#include "core/config_node.hpp"
#include "sim/simulate_sequence.hpp"
#include "support/test_data.hpp"

using namespace lidarmesh;
using namespace lidarmesh::sim;

namespace {

std::uint64_t fnv1a(const std::string& bytes) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (const char c : bytes) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ull;
    }
    return h;
}

using Hashes = std::map<std::string, std::uint64_t>;

// Simulates `config` and checks every file but simulation.yaml against `before`.
void checkSameBytes(const SimulationConfig& config, const std::string& tag, const Hashes& before) {
    const auto dir = test::scratchDir(tag);
    simulateSequence(config, dir.string());
    const auto files = test::readTree(dir);
    for (const auto& [name, hash] : before) {
        INFO(tag << ": " << name);
        REQUIRE(files.count(name) == 1);
        CHECK(fnv1a(files.at(name)) == hash);
    }
    CHECK(files.size() == before.size() + 1);  // and simulation.yaml
    const SimulationConfig back =
        readSimulationConfig(ConfigNode::load((dir / "simulation.yaml").string()));
    CHECK(back == config);
}

SimulationConfig defaults(const std::string& world) {
    SimulationConfig c;  // every key at its default, but 3 frames
    c.world = world;
    c.frames = 3;
    return c;
}

}  // namespace

TEST_CASE("the default configurations write the same bytes as before the realism options",
          "[sim][output]") {
    // lidarmesh simulate --world city --frames 3
    checkSameBytes(defaults("city"), "defaults_city",
                   {{"ground_truth.ply", 0xb53c4a8f3c59dc0aull},
                    {"poses/00.txt", 0x1be0ba42a2cf82b4ull},
                    {"sequences/00/calib.txt", 0xa562c4085de1c9b6ull},
                    {"sequences/00/times.txt", 0x2d0237988b648fcaull},
                    {"sequences/00/velodyne/000000.bin", 0xcbd84dab637980edull},
                    {"sequences/00/velodyne/000001.bin", 0xf28269d2e922b1edull},
                    {"sequences/00/velodyne/000002.bin", 0x468d4783350a48e9ull},
                    {"world.ply", 0x9060d0e0b26c4622ull}});

    // lidarmesh simulate --world rural --frames 3: woods and bushes, all foliage. The rural
    // terrain's bytes depend on the compiler (clang's build, the sanitizer tree, rounds its
    // noise functions otherwise), so they are pinned for gcc's build, where they were made.
#if defined(__clang__) || !defined(__GNUC__)
    WARN("the rural pins are those of gcc's build; this compiler's terrain rounds otherwise");
#else
    checkSameBytes(defaults("rural"), "defaults_rural",
                   {{"ground_truth.ply", 0x27769762bd00021eull},
                    {"poses/00.txt", 0xee7453f755fb9b22ull},
                    {"sequences/00/calib.txt", 0xa562c4085de1c9b6ull},
                    {"sequences/00/times.txt", 0x2d0237988b648fcaull},
                    {"sequences/00/velodyne/000000.bin", 0x6f9c56285f5c0266ull},
                    {"sequences/00/velodyne/000001.bin", 0x0da5e84224522874ull},
                    {"sequences/00/velodyne/000002.bin", 0xaccfa84b7c526affull},
                    {"world.ply", 0xaa70a3363416fb0aull}});
#endif

    // lidarmesh simulate --world city --frames 3 --motion-distortion --dynamic
    SimulationConfig busy = defaults("city");
    busy.lidar.motion_distortion = true;
    busy.city.moving_cars = 12;
    checkSameBytes(busy, "defaults_city_busy",
                   {{"ground_truth.ply", 0xbcbe71b8bf717073ull},
                    {"poses/00.txt", 0x1be0ba42a2cf82b4ull},
                    {"sequences/00/calib.txt", 0xa562c4085de1c9b6ull},
                    {"sequences/00/times.txt", 0x2d0237988b648fcaull},
                    {"sequences/00/timestamps/000000.bin", 0x8b63e7ff26eba6cfull},
                    {"sequences/00/timestamps/000001.bin", 0x46ee54ca289932adull},
                    {"sequences/00/timestamps/000002.bin", 0x4da759ab217a54c2ull},
                    {"sequences/00/velodyne/000000.bin", 0x6b725937adca662cull},
                    {"sequences/00/velodyne/000001.bin", 0x9fb174075188ee5eull},
                    {"sequences/00/velodyne/000002.bin", 0xffd1f81278ff5f4eull},
                    {"world.ply", 0x9060d0e0b26c4622ull}});
}
