// lidarmesh decimate MESH --out PLY [--max-error M] [--json FILE]: a mesh made compact within a
// bounded error (fusion/mesh_decimation.hpp): bit-identical vertices welded, near-planar
// regions decimated, the measured Hausdorff distance to the input at most M.

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/json_output.hpp"
#include "core/error.hpp"
#include "fusion/mesh_decimation.hpp"
#include "io/mesh_io.hpp"

namespace lidarmesh::cli {

namespace {

struct DecimateOptions {
    std::string mesh, out, json;
    double max_error = 0.01;
    double tile = 8.0;
};

int runDecimate(const DecimateOptions& o) {
    if (o.out == o.mesh) {
        throw ConfigError("decimate: --out '" + o.out +
                          "' is the input mesh; write the compact mesh to another file");
    }
    const TriangleMesh input = readPly(o.mesh);
    MeshDecimationConfig config;
    config.max_error = o.max_error;
    config.tile = o.tile;
    MeshDecimationReport r;
    const auto start = std::chrono::steady_clock::now();
    const TriangleMesh output = decimateMesh(input, config, &r);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    writePly(o.out, output);
    std::printf("%s: %zu triangles, %zu vertices (%zu after welding)\n", o.mesh.c_str(),
                r.input_triangles, r.input_vertices, r.welded_vertices);
    std::printf(
        "%s: %zu triangles, %zu vertices; measured error %.4f m (bound %.4f m); %zu of "
        "%zu tiles (%.0f m columns) kept undecimated, no simplification within the "
        "bound; %.1f s\n",
        o.out.c_str(), r.output_triangles, r.output_vertices, r.measured_error, o.max_error,
        r.tiles_kept, r.tiles, config.tile, seconds);
    if (!o.json.empty()) {
        const nlohmann::json j = {{"input", o.mesh},
                                  {"output", o.out},
                                  {"max_error_m", o.max_error},
                                  {"measured_error_m", r.measured_error},
                                  {"tile_m", config.tile},
                                  {"tiles", r.tiles},
                                  {"tiles_kept", r.tiles_kept},
                                  {"input_triangles", r.input_triangles},
                                  {"input_vertices", r.input_vertices},
                                  {"welded_vertices", r.welded_vertices},
                                  {"output_triangles", r.output_triangles},
                                  {"output_vertices", r.output_vertices},
                                  {"seconds", seconds}};
        writeJson(o.json, j);
    }
    return 0;
}

}  // namespace

void addDecimateCommand(CLI::App& app, Action& action) {
    auto* cmd = app.add_subcommand(
        "decimate", "Make a mesh compact: weld its vertices and decimate it within an error bound");
    auto o = std::make_shared<DecimateOptions>();
    cmd->add_option("mesh", o->mesh, "input mesh (PLY)")->required()->check(CLI::ExistingFile);
    cmd->add_option("-o,--out", o->out, "output mesh (PLY)")->required();
    cmd->add_option("-e,--max-error", o->max_error,
                    "largest distance between output and input surface [m], 0 = weld only")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_option("--tile", o->tile, "edge of the square columns decimated one by one [m]")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--json", o->json, "also write the figures as JSON to this file");
    cmd->callback([&action, o] { action = [o] { return runDecimate(*o); }; });
}

}  // namespace lidarmesh::cli
