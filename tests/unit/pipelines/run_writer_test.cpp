// A run's folders (mesh_tiles/, local_meshes/) are staged like its files: filled as
// `name`.partial while the run goes, and only a complete run replaces an earlier run's.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "pipelines/odometry/run_writer.hpp"
#include "support/test_data.hpp"

using namespace lidarmesh;
namespace fs = std::filesystem;

TEST_CASE("run writer: a staged folder replaces the earlier run's only when the run finishes",
          "[cli][badinput]") {
    const fs::path dir = test::scratchDir("run_writer_folders");
    fs::create_directories(dir / "mesh_tiles");
    std::ofstream(dir / "mesh_tiles" / "tile_0_0.ply") << "earlier run";
    // A failed run before this one left its tiles beside it.
    fs::create_directories(dir / "mesh_tiles.partial");
    std::ofstream(dir / "mesh_tiles.partial" / "tile_9_9.ply") << "failed run";
    {
        RunWriter writer(dir.string(), {"read"});
        const fs::path tiles = writer.stagedFolder("mesh_tiles", false);
        CHECK(tiles == dir / "mesh_tiles.partial");
        CHECK_FALSE(fs::exists(tiles));
        fs::create_directories(tiles);
        std::ofstream(tiles / "tile_1_0.ply") << "this run";
        // Until the run is complete, the earlier run's folder is as it was.
        CHECK(fs::exists(dir / "mesh_tiles" / "tile_0_0.ply"));
        writer.finish(nlohmann::json::object());
    }
    CHECK(fs::exists(dir / "mesh_tiles" / "tile_1_0.ply"));
    CHECK_FALSE(fs::exists(dir / "mesh_tiles" / "tile_0_0.ply"));
    CHECK_FALSE(fs::exists(dir / "mesh_tiles.partial"));
    CHECK(fs::exists(dir / "run.json"));

    // A resumed run continues what its killed run had written.
    fs::create_directories(dir / "local_meshes.partial");
    std::ofstream(dir / "local_meshes.partial" / "local_mesh_000030.ply") << "before the kill";
    RunWriter resumed(dir.string(), {"read"});
    const fs::path meshes = resumed.stagedFolder("local_meshes", true);
    CHECK(fs::exists(meshes / "local_mesh_000030.ply"));
    resumed.finish(nlohmann::json::object());
    CHECK(fs::exists(dir / "local_meshes" / "local_mesh_000030.ply"));
}
