#include "maps/map.hpp"

#include "io/mesh_io.hpp"

namespace lidarmesh {

bool Map::writeMesh(const std::string& path) const {
    const auto m = mesh();
    if (!m) return false;
    writePly(path, *m);
    return true;
}

}  // namespace lidarmesh
