#pragma once
// A map's global mesh as tiles, so that it stays compact in memory and the part the window
// left behind can leave memory altogether.
//
// - Tiles are square columns of `size` metres in x-y; a triangle belongs to the tile of its
//   centroid. A vertex used by triangles of two tiles is kept by both ("cut" vertices) and
//   welded again whenever tiles are joined, so the joined mesh has each vertex once.
// - Compact: vertices in 32-bit fixed point (2^-20 m, about 1 um) relative to the tile's
//   corner, 32-bit indices, float32 attributes; no normals (recomputed where needed). 12 bytes
//   a vertex like float32, but exact at any distance from the origin: a vertex snapped once
//   has the same world coordinates (bit for bit) in every tile that holds it, which is what
//   welding by position needs, where float32 relative to each tile would round differently.
// - A tile farther than a distance from the sensor is final: the window can no longer add to
//   it (unless the drive comes back). A final tile is decimated within a bound (optional, as
//   fusion/mesh_decimation.hpp, its cuts locked as borders so tiles stay welded) and, with a
//   spill folder, written there (tile_<x>_<y>.ply, plus index.csv) and dropped from memory.
//   Spilling changes where a tile is, never what it holds: a run with and one without a spill
//   folder give the same mesh.
// - take() hands a region back as one ordinary mesh (reading spilled tiles), for the fuser;
//   put() stores it again.

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/triangle_mesh.hpp"
#include "maps/detail/tile_codec.hpp"

namespace lidarmesh::maps_detail {

class MeshTiles {
public:
    // The vertex attribute take() marks cut vertices with (1) and put() reads; joined() and
    // writePly() leave it out.
    static constexpr const char* kCutAttribute = "tile_cut";

    // `v` on the 2^-20 m grid the tiles store: what put() makes of it.
    static Eigen::Vector3d snapped(const Eigen::Vector3d& v);

    // `size` [m], a whole number of metres >= 1 (tile corners must lie on the 2^-20 m grid).
    explicit MeshTiles(double size);

    // From now on, final tiles are written to `folder` (created) and leave memory.
    void spillTo(const std::string& folder);

    // Removes every tile whose vertices' bounding box meets [lo, hi] and returns them joined
    // (cut vertices welded, each marked in kCutAttribute). Spilled tiles are read back.
    TriangleMesh take(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
    // Splits `mesh` into tiles by triangle centroid and stores it (triangle normals and vertex
    // normals are not kept; attributes are, as float32). A tile that is already stored gets
    // the triangles added.
    void put(const TriangleMesh& mesh);

    // Tiles not yet final whose column lies farther than `distance` (in x-y) from every one of
    // `positions` (all of them, if it is empty) become final: decimated within `max_error` if > 0,
    // and spilled if a folder is set.
    void finalizeFarFrom(const std::vector<Eigen::Vector3d>& positions, double distance,
                         double max_error);

    // Every tile joined into one mesh (spilled tiles read back).
    TriangleMesh joined() const;
    // The same mesh written as writePly() would write joined(), holding one tile at a time.
    void writePly(const std::string& path) const;

    struct Sizes {
        std::size_t tiles = 0, spilled_tiles = 0, final_tiles = 0;
        std::size_t vertices = 0, triangles = 0;  // as stored (cut vertices once per tile)
        std::size_t memory_geometry = 0;          // bytes in memory: vertices, triangles
        std::size_t memory_attributes = 0;        // bytes in memory: attributes, cut flags
        std::size_t spilled_bytes = 0;            // the spilled tiles' compact bytes
    };
    Sizes sizes() const;

private:
    using Key = std::uint64_t;  // packed column (x, y)
    // The geometry is empty while the tile is held encoded or spilled.
    struct Tile : TileGeometry {
        Eigen::Vector3d lo, hi;  // bounds of the vertices, world frame
        bool final = false;
        bool spilled = false;                        // the content is in its file, not in memory
        std::shared_ptr<const EncodedTile> encoded;  // a final tile's content, in memory
        std::size_t vertex_count = 0, triangle_count = 0, attribute_count = 0;
        std::size_t encoded_bytes = 0;  // of a final tile (encoded, or spilled after encoding)
        bool inMemory() const { return !spilled && !encoded; }
        std::size_t compactBytes() const;
    };

    using Units = std::array<std::int64_t, 3>;  // a vertex snapped to 2^-20 m, world frame
    // Adds the triangles `triangle_ids` of `mesh` (its vertices snapped to `units`, cut flags
    // `cut`) to `tile` with the vertices they use, in first use, or with every vertex of the
    // mesh in its order (`all_vertices`); `local` is -1 for every vertex on entry and return.
    void addToTile(Tile& tile, Key key, const TriangleMesh& mesh,
                   const std::vector<std::size_t>& triangle_ids, const std::vector<Units>& units,
                   const std::vector<bool>& cut, std::vector<int>& local, bool all_vertices) const;
    // A tile holding all of `mesh` (cut flags from kCutAttribute).
    Tile tileOf(Key key, const TriangleMesh& mesh, bool all_vertices) const;
    Key keyOf(const Eigen::Vector3d& p) const;
    Eigen::Vector2i columnOf(Key key) const;
    std::int64_t cornerUnits(Key key, int axis) const;  // the tile's corner, in 2^-20 m
    std::string fileOf(Key key) const;
    // The tile's content in memory (read from its file if spilled, decoded if encoded).
    Tile load(Key key, const Tile& tile) const;
    // f(content) with the tile's content, read or decoded for the call if need be.
    template <class F>
    void withContent(Key key, const Tile& stored, F&& f) const;
    void spill(Key key, Tile& tile);
    void writeIndex() const;
    // Appends `tile`'s triangles to `mesh`, welding cut vertices through `welded`.
    void appendTo(TriangleMesh& mesh, Key key, const Tile& tile, std::map<Units, int>& welded,
                  bool mark_cuts) const;

    double size_;
    std::optional<std::string> folder_;
    std::map<Key, Tile> tiles_;  // ordered: joined meshes do not depend on hash order
};

}  // namespace lidarmesh::maps_detail
