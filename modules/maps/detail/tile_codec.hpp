#pragma once
// A final mesh tile, compressed: the form a tile keeps once the window can no longer change
// it. meshoptimizer's vertex and index codecs (Kapoulkine, meshoptimizer 0.18, "vertex/index
// buffer compression"), then zstd on each stream, as meshoptimizer's documentation advises.
// Measured on the 300-frame simulated city (modules/maps/README.md, "Compact maps"): PUMA's
// global mesh 25 B a triangle plain, 4.6 encoded; realtime.yaml's 2.7.
//
// - Cut vertices (shared with another tile, which may not be final) stay exact in the tiles'
//   32-bit fixed point, so they still weld with their twins bit for bit. Other vertices stay
//   exact too, or, with `coarse`, are rounded to 2^-12 m (0.24 mm; a vertex moves at most
//   kCoarseError), which is what lets the vertex codec drop a byte a coordinate; a caller
//   that decimated within a bound counts kCoarseError in it.
// - Triangles are reordered for the codecs (vertex cache, then vertex fetch order) and the
//   index codec may rotate a triangle's corners (its winding is kept).
// - Attributes keep 11 significant bits (meshopt_quantizeFloat: relative error <= 2^-11, a
//   view distance of 50 m within 2.5 cm, support counts up to 2048 exact); cut flags are one
//   bit a vertex.
// encodeTile() leaves `tile` as decodeTile() will give it back, so a tile's content does not
// depend on whether it is held encoded, plain, or spilled to a PLY file.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace lidarmesh::maps_detail {

// A tile's geometry as MeshTiles holds it: vertices in fixed point (2^-20 m) relative to the
// tile's corner, triangles by local index, float32 attributes, and which vertices are cut.
struct TileGeometry {
    std::vector<Eigen::Vector3i> vertices;
    std::vector<Eigen::Matrix<std::uint32_t, 3, 1>> triangles;
    std::map<std::string, std::vector<float>> attributes;
    std::vector<bool> cut;
};

struct EncodedTile {
    std::size_t vertex_count = 0, triangle_count = 0;
    std::vector<unsigned char> vertices, cut_low_bits, triangles, cut;
    std::map<std::string, std::vector<unsigned char>> attributes;
    std::size_t bytes() const;
};

// The farthest `coarse` moves a vertex: half the diagonal of a 2^-12 m cube [m].
inline constexpr double kCoarseError = 0.000211;

// Reorders and rounds `tile` as described above and returns its encoding.
EncodedTile encodeTile(TileGeometry& tile, bool coarse);

// The tile encodeTile() left; throws DataError if `encoded` is not a valid encoding.
TileGeometry decodeTile(const EncodedTile& encoded);

}  // namespace lidarmesh::maps_detail
