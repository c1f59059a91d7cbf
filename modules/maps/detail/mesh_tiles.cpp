#include "maps/detail/mesh_tiles.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include <tbb/parallel_for.h>

#include "core/error.hpp"
#include "fusion/mesh_decimation.hpp"
#include "io/atomic_file.hpp"
#include "io/mesh_io.hpp"
#include "io/ply_mesh_stream.hpp"

namespace lidarmesh::maps_detail {

namespace {

constexpr double kUnitsPerMetre = 1048576.0;  // 2^20: fixed point of 2^-20 m
constexpr int kColumnBias = 1 << 30;

using Units = std::array<std::int64_t, 3>;

Units snap(const Eigen::Vector3d& v) {
    return {std::llround(v.x() * kUnitsPerMetre), std::llround(v.y() * kUnitsPerMetre),
            std::llround(v.z() * kUnitsPerMetre)};
}

Eigen::Vector3d metres(const Units& u) {
    return Eigen::Vector3d(static_cast<double>(u[0]), static_cast<double>(u[1]),
                           static_cast<double>(u[2])) /
           kUnitsPerMetre;
}

// x-y distance from p to the square column [x0, x0 + size] x [y0, y0 + size].
double columnDistance(const Eigen::Vector3d& p, double x0, double y0, double size) {
    const double dx = std::max({x0 - p.x(), 0.0, p.x() - (x0 + size)});
    const double dy = std::max({y0 - p.y(), 0.0, p.y() - (y0 + size)});
    return std::hypot(dx, dy);
}

}  // namespace

std::size_t MeshTiles::Tile::compactBytes() const {
    if (encoded_bytes > 0) return encoded_bytes;
    return vertex_count * (sizeof(Eigen::Vector3i) + attribute_count * sizeof(float)) +
           (vertex_count + 7) / 8 + triangle_count * 3 * sizeof(std::uint32_t);
}

MeshTiles::MeshTiles(double size) : size_(size) {
    if (!(size >= 1.0) || size != std::floor(size) || size > 4096.0) {
        throw ConfigError("mesh tiles: size " + std::to_string(size) +
                          " m; expected a whole number of metres in [1, 4096]");
    }
}

void MeshTiles::spillTo(const std::string& folder) {
    std::error_code error;
    std::filesystem::remove_all(folder, error);  // the tiles of an earlier run in this folder
    std::filesystem::create_directories(folder, error);
    if (error) throw DataError(folder + ": cannot create the mesh tile folder: " + error.message());
    folder_ = folder;
}

MeshTiles::Key MeshTiles::keyOf(const Eigen::Vector3d& p) const {
    const auto x = static_cast<std::int64_t>(std::floor(p.x() / size_)) + kColumnBias;
    const auto y = static_cast<std::int64_t>(std::floor(p.y() / size_)) + kColumnBias;
    return (static_cast<Key>(x) << 32) | static_cast<Key>(y & 0xffffffff);
}

Eigen::Vector2i MeshTiles::columnOf(Key key) const {
    return {static_cast<int>(static_cast<std::int64_t>(key >> 32) - kColumnBias),
            static_cast<int>(static_cast<std::int64_t>(key & 0xffffffff) - kColumnBias)};
}

std::int64_t MeshTiles::cornerUnits(Key key, int axis) const {
    if (axis == 2) return 0;
    const auto column = static_cast<std::int64_t>(columnOf(key)[axis]);
    return column * static_cast<std::int64_t>(size_) * static_cast<std::int64_t>(kUnitsPerMetre);
}

std::string MeshTiles::fileOf(Key key) const {
    const Eigen::Vector2i c = columnOf(key);
    return *folder_ + "/tile_" + std::to_string(c.x()) + "_" + std::to_string(c.y()) + ".ply";
}

void MeshTiles::put(const TriangleMesh& mesh) {
    if (mesh.empty()) return;
    const std::size_t nv = mesh.vertices.size();
    const auto cut_it = mesh.vertex_attributes.find(kCutAttribute);
    const std::vector<double>* was_cut =
        cut_it == mesh.vertex_attributes.end() ? nullptr : &cut_it->second;

    // Which tile each triangle goes to, and the vertices used by more than one tile.
    constexpr Key kNone = std::numeric_limits<Key>::max();
    std::vector<Key> first(nv, kNone);
    std::vector<bool> cut(nv, false);
    std::map<Key, std::vector<std::size_t>> groups;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        const Eigen::Vector3d c =
            (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
        const Key key = keyOf(c);
        groups[key].push_back(t);
        for (int k = 0; k < 3; ++k) {
            const auto v = static_cast<std::size_t>(tri[k]);
            if (first[v] == kNone) {
                first[v] = key;
            } else if (first[v] != key) {
                cut[v] = true;
            }
        }
    }
    std::vector<Units> units(nv);
    for (std::size_t v = 0; v < nv; ++v) {
        units[v] = snap(mesh.vertices[v]);
        if (was_cut && (*was_cut)[v] != 0.0) cut[v] = true;
    }

    std::vector<int> local(nv, -1);
    bool index_changed = false;
    for (const auto& [key, triangle_ids] : groups) {
        Tile& tile = tiles_[key];
        if (!tile.inMemory()) {
            const bool was_spilled = tile.spilled;
            tile = load(key, tile);
            if (was_spilled) {
                std::filesystem::remove(fileOf(key));
                index_changed = true;
            }
        }
        tile.final = false;
        addToTile(tile, key, mesh, triangle_ids, units, cut, local, false);
    }
    if (index_changed) writeIndex();
}

Eigen::Vector3d MeshTiles::snapped(const Eigen::Vector3d& v) { return metres(snap(v)); }

void MeshTiles::addToTile(Tile& tile, Key key, const TriangleMesh& mesh,
                          const std::vector<std::size_t>& triangle_ids,
                          const std::vector<Units>& units, const std::vector<bool>& cut,
                          std::vector<int>& local, bool all_vertices) const {
    // The vertices added: every one in order, or those the triangles use, in first use.
    std::vector<std::size_t> added;
    const std::size_t before = tile.vertices.size();
    auto add = [&](std::size_t v) {
        if (local[v] >= 0) return;
        local[v] = static_cast<int>(before + added.size());
        added.push_back(v);
    };
    if (all_vertices) {
        for (std::size_t v = 0; v < mesh.vertices.size(); ++v) add(v);
    }
    for (const std::size_t t : triangle_ids) {
        for (int k = 0; k < 3; ++k) add(static_cast<std::size_t>(mesh.triangles[t][k]));
    }
    for (const std::size_t v : added) {
        Eigen::Vector3i q;
        for (int a = 0; a < 3; ++a) {
            const std::int64_t d = units[v][a] - cornerUnits(key, a);
            if (d < std::numeric_limits<std::int32_t>::min() ||
                d > std::numeric_limits<std::int32_t>::max()) {
                throw DataError(
                    "mesh tiles: a vertex lies more than 2 km from its tile's corner "
                    "(x, y) or from z = 0; use a larger tile size");
            }
            q[a] = static_cast<int>(d);
        }
        const Eigen::Vector3d p = metres(units[v]);
        if (tile.vertices.empty()) tile.lo = tile.hi = p;
        tile.lo = tile.lo.cwiseMin(p);
        tile.hi = tile.hi.cwiseMax(p);
        tile.vertices.push_back(q);
        tile.cut.push_back(cut[v]);
    }
    for (const std::size_t t : triangle_ids) {
        const auto& tri = mesh.triangles[t];
        tile.triangles.emplace_back(static_cast<std::uint32_t>(local[tri[0]]),
                                    static_cast<std::uint32_t>(local[tri[1]]),
                                    static_cast<std::uint32_t>(local[tri[2]]));
    }
    // Attributes: the mesh's, for the vertices just added; zeros where one side lacks one.
    for (const auto& [name, values] : mesh.vertex_attributes) {
        if (name == kCutAttribute) continue;
        auto& column = tile.attributes[name];
        column.resize(before, 0.0f);
        for (const std::size_t v : added) column.push_back(static_cast<float>(values[v]));
    }
    for (auto& [name, column] : tile.attributes) column.resize(tile.vertices.size(), 0.0f);
    for (const std::size_t v : added) local[v] = -1;
    tile.vertex_count = tile.vertices.size();
    tile.triangle_count = tile.triangles.size();
    tile.attribute_count = tile.attributes.size();
}

MeshTiles::Tile MeshTiles::tileOf(Key key, const TriangleMesh& mesh, bool all_vertices) const {
    const std::size_t nv = mesh.vertices.size();
    std::vector<Units> units(nv);
    std::vector<bool> cut(nv, false);
    const auto it = mesh.vertex_attributes.find(kCutAttribute);
    for (std::size_t v = 0; v < nv; ++v) {
        units[v] = snap(mesh.vertices[v]);
        cut[v] = it != mesh.vertex_attributes.end() && it->second[v] != 0.0;
    }
    std::vector<std::size_t> all(mesh.triangles.size());
    for (std::size_t t = 0; t < all.size(); ++t) all[t] = t;
    std::vector<int> local(nv, -1);
    Tile tile;
    addToTile(tile, key, mesh, all, units, cut, local, all_vertices);
    return tile;
}

void MeshTiles::appendTo(TriangleMesh& mesh, Key key, const Tile& tile,
                         std::map<Units, int>& welded, bool mark_cuts) const {
    const std::size_t before = mesh.vertices.size();
    std::vector<int> index(tile.vertices.size());
    std::vector<std::size_t> added;
    for (std::size_t v = 0; v < tile.vertices.size(); ++v) {
        Units u;
        for (int a = 0; a < 3; ++a) u[a] = cornerUnits(key, a) + tile.vertices[v][a];
        if (tile.cut[v]) {
            const auto [it, inserted] = welded.emplace(u, static_cast<int>(mesh.vertices.size()));
            index[v] = it->second;
            if (!inserted) continue;
        } else {
            index[v] = static_cast<int>(mesh.vertices.size());
        }
        mesh.vertices.push_back(metres(u));
        added.push_back(v);
    }
    for (const auto& [name, column] : tile.attributes) {
        auto& values = mesh.vertex_attributes[name];
        values.resize(before, 0.0);
        for (const std::size_t v : added) values.push_back(column[v]);
    }
    if (mark_cuts) {
        auto& values = mesh.vertex_attributes[kCutAttribute];
        values.resize(before, 0.0);
        for (const std::size_t v : added) values.push_back(tile.cut[v] ? 1.0 : 0.0);
    }
    for (auto& [name, values] : mesh.vertex_attributes) values.resize(mesh.vertices.size(), 0.0);
    for (const auto& t : tile.triangles) {
        mesh.triangles.emplace_back(index[t[0]], index[t[1]], index[t[2]]);
    }
}

TriangleMesh MeshTiles::take(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    TriangleMesh mesh;
    std::map<Units, int> welded;
    bool index_changed = false;
    for (auto it = tiles_.begin(); it != tiles_.end();) {
        const Tile& tile = it->second;
        const bool meets =
            (tile.lo.array() <= hi.array()).all() && (tile.hi.array() >= lo.array()).all();
        if (!meets) {
            ++it;
            continue;
        }
        withContent(it->first, tile,
                    [&](const Tile& content) { appendTo(mesh, it->first, content, welded, true); });
        if (tile.spilled) {
            std::filesystem::remove(fileOf(it->first));
            index_changed = true;
        }
        it = tiles_.erase(it);
    }
    if (index_changed) writeIndex();
    return mesh;
}

void MeshTiles::finalizeFarFrom(const std::vector<Eigen::Vector3d>& positions, double distance,
                                double max_error) {
    std::vector<std::pair<Key, Tile*>> finals;
    for (auto& [key, tile] : tiles_) {
        if (tile.final) continue;
        const Eigen::Vector2i c = columnOf(key);
        const double x0 = c.x() * size_, y0 = c.y() * size_;
        bool far = true;
        for (const auto& p : positions) far = far && columnDistance(p, x0, y0, size_) > distance;
        if (far) finals.emplace_back(key, &tile);
    }
    if (finals.empty()) return;
    // Coarse vertices (0.24 mm, tile_codec.hpp) take their share of the bound; a bound too
    // small to share keeps the vertices exact.
    const bool coarse = max_error >= 2.0 * kCoarseError;
    // Each tile on its own, so in parallel (each decimation is parallel over its 8 m columns
    // too): at the end of a drive most tiles become final at once, and one at a time left a
    // core idle while the largest column of each tile finished.
    tbb::parallel_for(std::size_t{0}, finals.size(), [&](std::size_t i) {
        const Key key = finals[i].first;
        Tile& tile = *finals[i].second;
        if (max_error > 0.0 && !tile.triangles.empty()) {
            // Cut vertices lie on the tile's open border, which the decimation keeps.
            TriangleMesh mesh;
            std::map<Units, int> welded;
            appendTo(mesh, key, tile, welded, true);
            MeshDecimationConfig decimation;
            decimation.max_error = coarse ? max_error - kCoarseError : max_error;
            tile = tileOf(key, decimateMesh(mesh, decimation), false);
        }
        tile.final = true;
        tile.encoded = std::make_shared<const EncodedTile>(encodeTile(tile, coarse));
        tile.encoded_bytes = tile.encoded->bytes();
    });
    // Written in key order, as before.
    for (auto& [key, tile_ptr] : finals) {
        Tile& tile = *tile_ptr;
        if (folder_) {
            spill(key, tile);
        } else {
            static_cast<TileGeometry&>(tile) = TileGeometry{};
            for (const auto& [name, stream] : tile.encoded->attributes) tile.attributes[name];
        }
    }
    if (folder_) writeIndex();
}

MeshTiles::Tile MeshTiles::load(Key key, const Tile& tile) const {
    if (tile.inMemory()) return tile;
    if (!tile.spilled) {
        Tile content = tile;
        static_cast<TileGeometry&>(content) = decodeTile(*tile.encoded);
        content.encoded.reset();
        content.encoded_bytes = 0;
        return content;
    }
    const TriangleMesh mesh = readPly(fileOf(key));
    Tile content = tileOf(key, mesh, true);  // as it was stored, vertex for vertex
    content.final = tile.final;
    if (content.vertex_count != tile.vertex_count ||
        content.triangle_count != tile.triangle_count) {
        throw DataError(fileOf(key) + ": " + std::to_string(content.vertex_count) +
                        " vertices and " + std::to_string(content.triangle_count) +
                        " triangles, but the map wrote " + std::to_string(tile.vertex_count) +
                        " and " + std::to_string(tile.triangle_count) +
                        "; the tile folder was changed during the run");
    }
    return content;
}

void MeshTiles::spill(Key key, Tile& tile) {
    TriangleMesh mesh;
    std::map<Units, int> welded;
    // Cut vertices are not welded within a tile (they are unique in it), so this keeps the
    // tile's vertices one to one, in order.
    appendTo(mesh, key, tile, welded, true);
    lidarmesh::writePly(fileOf(key), mesh);
    Tile stub;
    stub.lo = tile.lo;
    stub.hi = tile.hi;
    stub.final = tile.final;
    stub.spilled = true;
    stub.vertex_count = tile.vertex_count;
    stub.triangle_count = tile.triangle_count;
    stub.attribute_count = tile.attribute_count;
    stub.encoded_bytes = tile.encoded_bytes;
    for (const auto& [name, column] : tile.attributes) stub.attributes[name];  // names only
    tile = std::move(stub);
}

void MeshTiles::writeIndex() const {
    if (!folder_) return;
    AtomicFile file(*folder_ + "/index.csv");
    std::ostream& out = file.stream();
    out.precision(17);
    out << "tile_x,tile_y,file,size_m,final,vertices,triangles,min_x,min_y,min_z,max_x,max_y,"
           "max_z\n";
    for (const auto& [key, tile] : tiles_) {
        if (!tile.spilled) continue;
        const Eigen::Vector2i c = columnOf(key);
        out << c.x() << ',' << c.y() << ','
            << std::filesystem::path(fileOf(key)).filename().string() << ',' << size_ << ','
            << (tile.final ? 1 : 0) << ',' << tile.vertex_count << ',' << tile.triangle_count;
        for (int a = 0; a < 3; ++a) out << ',' << tile.lo[a];
        for (int a = 0; a < 3; ++a) out << ',' << tile.hi[a];
        out << '\n';
    }
    file.commit();
}

template <class F>
void MeshTiles::withContent(Key key, const Tile& stored, F&& f) const {
    if (stored.inMemory()) {
        f(stored);
        return;
    }
    const Tile content = load(key, stored);
    f(content);
}

TriangleMesh MeshTiles::joined() const {
    TriangleMesh mesh;
    std::map<Units, int> welded;
    // Named copies, not structured bindings: lambdas cannot capture those before C++20 (clang
    // refuses; gcc accepts it as an extension).
    for (const auto& entry : tiles_) {
        const Key key = entry.first;
        const auto& stored = entry.second;
        withContent(key, stored,
                    [&](const Tile& tile) { appendTo(mesh, key, tile, welded, false); });
    }
    return mesh;
}

void MeshTiles::writePly(const std::string& path) const {
    // Pass 1: the vertex count once cut vertices are welded; pass 2: the vertices, each tile's
    // first index noted; pass 3: the faces. Spilled tiles are read once a pass.
    std::vector<std::string> names;
    for (const auto& [key, tile] : tiles_) {
        for (const auto& [name, column] : tile.attributes) {
            if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
        }
    }
    std::sort(names.begin(), names.end());
    std::map<Units, int> welded;  // cut vertex -> output index, -1 until written
    std::size_t vertices = 0, faces = 0;
    auto unitsOf = [&](Key key, const Tile& tile, std::size_t v) {
        Units u;
        for (int a = 0; a < 3; ++a) u[a] = cornerUnits(key, a) + tile.vertices[v][a];
        return u;
    };
    for (const auto& entry : tiles_) {
        const Key key = entry.first;
        const auto& stored = entry.second;
        withContent(key, stored, [&](const Tile& tile) {
            for (std::size_t v = 0; v < tile.vertices.size(); ++v) {
                if (!tile.cut[v] || welded.emplace(unitsOf(key, tile, v), -1).second) ++vertices;
            }
            faces += tile.triangles.size();
        });
    }
    PlyMeshStreamWriter out(path, vertices, faces, names);
    std::map<Key, int> first_index;
    int next = 0;
    std::vector<float> values(names.size());
    for (const auto& entry : tiles_) {
        const Key key = entry.first;
        const auto& stored = entry.second;
        first_index[key] = next;
        withContent(key, stored, [&](const Tile& tile) {
            for (std::size_t v = 0; v < tile.vertices.size(); ++v) {
                const Units u = unitsOf(key, tile, v);
                if (tile.cut[v]) {
                    int& at = welded[u];
                    if (at >= 0) continue;
                    at = next;
                }
                for (std::size_t a = 0; a < names.size(); ++a) {
                    const auto it = tile.attributes.find(names[a]);
                    values[a] = it == tile.attributes.end() ? 0.0f : it->second[v];
                }
                out.vertex(metres(u), values.data());
                ++next;
            }
        });
    }
    for (const auto& entry : tiles_) {
        const Key key = entry.first;
        const auto& stored = entry.second;
        withContent(key, stored, [&](const Tile& tile) {
            std::vector<int> index(tile.vertices.size());
            int counter = first_index[key];
            for (std::size_t v = 0; v < tile.vertices.size(); ++v) {
                if (tile.cut[v]) {
                    index[v] = welded[unitsOf(key, tile, v)];
                    if (index[v] == counter) ++counter;
                } else {
                    index[v] = counter++;
                }
            }
            for (const auto& t : tile.triangles) out.face(index[t[0]], index[t[1]], index[t[2]]);
        });
    }
    out.commit();
}

MeshTiles::Sizes MeshTiles::sizes() const {
    Sizes s;
    for (const auto& [key, tile] : tiles_) {
        ++s.tiles;
        s.vertices += tile.vertex_count;
        s.triangles += tile.triangle_count;
        if (tile.final) ++s.final_tiles;
        if (tile.spilled) {
            ++s.spilled_tiles;
            s.spilled_bytes += tile.compactBytes();
            continue;
        }
        if (tile.encoded) {
            const EncodedTile& e = *tile.encoded;
            s.memory_geometry += e.vertices.size() + e.triangles.size();
            s.memory_attributes += e.bytes() - e.vertices.size() - e.triangles.size();
            continue;
        }
        s.memory_geometry += tile.vertex_count * sizeof(Eigen::Vector3i) +
                             tile.triangle_count * 3 * sizeof(std::uint32_t);
        s.memory_attributes +=
            tile.vertex_count * tile.attribute_count * sizeof(float) + (tile.vertex_count + 7) / 8;
    }
    return s;
}

}  // namespace lidarmesh::maps_detail
