#pragma once
// How a map keeps its global mesh when it keeps it as tiles (maps/detail/mesh_tiles.hpp): the
// tile size, when a tile is final (decimated, then spilled to <out>/mesh_tiles/ and dropped
// from memory), and the decimation bound. Shared by map: mesh and map: tsdf_blocks.
//
//   global_mesh: {tile: 32, final_distance: 60, max_error: 0.01, spill: true}

#include <cmath>

#include "core/config.hpp"

namespace lidarmesh {

struct GlobalMeshConfig : lidarmesh::Config<GlobalMeshConfig> {
    double tile = 32.0;
    double final_distance = 0.0;
    double max_error = 0.0;
    bool spill = true;
    template <class V>
    void fields(V& v) {
        v("tile", tile, "edge of the square columns the global mesh is kept in [m]");
        v("final_distance", final_distance,
          "a tile farther than this from the sensor is final (decimated, spilled) [m], "
          "0 = never");
        v("max_error", max_error,
          "decimate final tiles within this distance of their surface [m], 0 = off");
        v("spill", spill, "write final tiles to <out>/mesh_tiles/ and drop them from memory");
    }
    void validate(const ConfigNode& node) const {
        require(tile >= 1.0 && tile <= 4096.0 && tile == std::floor(tile), node, "tile",
                "a whole number of metres in [1, 4096]", tile);
        require(final_distance >= 0.0, node, "final_distance", ">= 0 m (0 = never)",
                final_distance);
        require(max_error >= 0.0, node, "max_error", ">= 0 m (0 = off)", max_error);
        if (max_error > 0.0 && final_distance <= 0.0) {
            node["max_error"].fail(
                "decimates final tiles, but final_distance is 0 (no tile is ever final); set "
                "final_distance > 0 m, or max_error: 0");
        }
    }
};

}  // namespace lidarmesh
