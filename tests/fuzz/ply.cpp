// PLY, ASCII and binary, with our attributes (io/mesh_io.hpp: parsePly, the mesh reader; and
// io/scan_file.hpp: parsePlyScan, the same parser as a scan).
#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "io/scan_file.hpp"
#include "support/fuzz_target.hpp"

void lidarmesh::fuzz::fuzzOne(const std::string& bytes) {
    // A point cloud (no faces) is a valid scan but also a valid mesh; the mesh reader decides.
    try {
        parsePlyScan(bytes, "scan.ply");
    } catch (const Error&) {
    }
    parsePly(bytes, "mesh.ply");
}
