#include "maps/detail/tile_codec.hpp"

#include <meshoptimizer.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>

#include "core/error.hpp"

namespace lidarmesh::maps_detail {

namespace {

constexpr int kAttributeMantissaBits = 10;  // + the implicit bit: 11 significant bits
constexpr int kCoarseShift = 8;             // 2^-20 m units -> 2^-12 m
constexpr int kZstdLevel = 9;  // tiles are compressed once; level 9 is 8-12 % smaller than 3

std::vector<unsigned char> compress(const std::vector<unsigned char>& bytes) {
    std::vector<unsigned char> out(ZSTD_compressBound(bytes.size()));
    const std::size_t n =
        ZSTD_compress(out.data(), out.size(), bytes.data(), bytes.size(), kZstdLevel);
    if (ZSTD_isError(n)) {
        throw DataError(std::string("mesh tile: zstd: ") + ZSTD_getErrorName(n));
    }
    out.resize(n);
    return out;
}

std::vector<unsigned char> decompress(const std::vector<unsigned char>& bytes, const char* what) {
    const unsigned long long size = ZSTD_getFrameContentSize(bytes.data(), bytes.size());
    if (size == ZSTD_CONTENTSIZE_ERROR || size == ZSTD_CONTENTSIZE_UNKNOWN || size > (1ull << 34)) {
        throw DataError(std::string("mesh tile: the encoded ") + what + " are not a zstd frame");
    }
    std::vector<unsigned char> out(size);
    const std::size_t n = ZSTD_decompress(out.data(), out.size(), bytes.data(), bytes.size());
    if (ZSTD_isError(n) || n != size) {
        throw DataError(std::string("mesh tile: the encoded ") + what + " do not decompress");
    }
    return out;
}

template <class T>
std::vector<unsigned char> encodeStream(const std::vector<T>& values) {
    std::vector<unsigned char> out(meshopt_encodeVertexBufferBound(values.size(), sizeof(T)));
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), values.data(), values.size(),
                                          sizeof(T)));
    return compress(out);
}

template <class T>
std::vector<T> decodeStream(const std::vector<unsigned char>& bytes, std::size_t count,
                            const char* what) {
    std::vector<T> values(count);
    if (count == 0) return values;
    const std::vector<unsigned char> raw = decompress(bytes, what);
    if (meshopt_decodeVertexBuffer(values.data(), count, sizeof(T), raw.data(), raw.size()) != 0) {
        throw DataError(std::string("mesh tile: the encoded ") + what + " do not decode");
    }
    return values;
}

std::vector<Eigen::Matrix<std::uint32_t, 3, 1>> decodeTriangles(
    const std::vector<unsigned char>& bytes, std::size_t count) {
    std::vector<Eigen::Matrix<std::uint32_t, 3, 1>> triangles(count);
    if (count == 0) return triangles;
    const std::vector<unsigned char> raw = decompress(bytes, "triangles");
    std::vector<unsigned int> indices(3 * count);
    if (meshopt_decodeIndexBuffer(indices.data(), indices.size(), sizeof(unsigned int), raw.data(),
                                  raw.size()) != 0) {
        throw DataError("mesh tile: the encoded triangles do not decode");
    }
    for (std::size_t t = 0; t < count; ++t) {
        triangles[t] = {indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]};
    }
    return triangles;
}

// Coordinates split as high = u >> kCoarseShift for every vertex (what the vertex codec
// compresses well) and the low bits of cut vertices only, in their order.
void splitCoordinates(const std::vector<Eigen::Vector3i>& vertices, const std::vector<bool>& cut,
                      std::vector<Eigen::Vector3i>& high, std::vector<unsigned char>& low) {
    high.resize(vertices.size());
    for (std::size_t v = 0; v < vertices.size(); ++v) {
        for (int a = 0; a < 3; ++a) {
            high[v][a] = vertices[v][a] >> kCoarseShift;  // floor, also below zero
            if (cut[v]) low.push_back(static_cast<unsigned char>(vertices[v][a] & 0xff));
        }
    }
}

}  // namespace

std::size_t EncodedTile::bytes() const {
    std::size_t n = vertices.size() + cut_low_bits.size() + triangles.size() + cut.size();
    for (const auto& [name, stream] : attributes) n += stream.size();
    return n;
}

EncodedTile encodeTile(TileGeometry& tile, bool coarse) {
    const std::size_t nv = tile.vertices.size(), nt = tile.triangles.size();
    EncodedTile encoded;
    encoded.vertex_count = nv;
    encoded.triangle_count = nt;
    // Vertex cache order, then the vertices in first use: consecutive indices and nearby
    // vertices one after another are what the codecs store in few bits.
    std::vector<unsigned int> indices(3 * nt);
    for (std::size_t t = 0; t < nt; ++t) {
        for (int k = 0; k < 3; ++k) indices[3 * t + k] = tile.triangles[t][k];
    }
    meshopt_optimizeVertexCache(indices.data(), indices.data(), indices.size(), nv);
    std::vector<unsigned int> remap(nv);
    const std::size_t used =
        meshopt_optimizeVertexFetchRemap(remap.data(), indices.data(), indices.size(), nv);
    // A vertex no triangle uses (none in a tile MeshTiles builds) keeps its place at the end.
    std::size_t next = used;
    for (auto& r : remap) {
        if (r == ~0u) r = static_cast<unsigned int>(next++);
    }
    meshopt_remapIndexBuffer(indices.data(), indices.data(), indices.size(), remap.data());
    auto reorder = [&](auto& column) {
        auto copy = column;
        for (std::size_t v = 0; v < nv; ++v) column[remap[v]] = copy[v];
    };
    reorder(tile.vertices);
    reorder(tile.cut);
    for (auto& [name, column] : tile.attributes) {
        reorder(column);
        for (float& value : column) value = meshopt_quantizeFloat(value, kAttributeMantissaBits);
    }

    std::vector<Eigen::Vector3i> high;
    if (coarse) {
        constexpr int kHalf = 1 << (kCoarseShift - 1);
        for (std::size_t v = 0; v < nv; ++v) {
            if (tile.cut[v]) continue;
            for (int a = 0; a < 3; ++a) {
                const std::int64_t u = tile.vertices[v][a];
                // Times 2^shift, not << shift: below the tile's corner u is negative, and
                // shifting a negative value left is undefined before C++20 (UBSan).
                tile.vertices[v][a] = static_cast<int>(((u + kHalf) >> kCoarseShift) *
                                                       (std::int64_t{1} << kCoarseShift));
            }
        }
        splitCoordinates(tile.vertices, tile.cut, high, encoded.cut_low_bits);
        encoded.cut_low_bits = compress(encoded.cut_low_bits);
        encoded.vertices = encodeStream(high);
    } else {
        encoded.vertices = encodeStream(tile.vertices);
    }
    std::vector<unsigned char> index_bytes(meshopt_encodeIndexBufferBound(indices.size(), nv));
    index_bytes.resize(meshopt_encodeIndexBuffer(index_bytes.data(), index_bytes.size(),
                                                 indices.data(), indices.size()));
    encoded.triangles = compress(index_bytes);
    for (const auto& [name, column] : tile.attributes) {
        encoded.attributes[name] = encodeStream(column);
    }
    encoded.cut.assign((nv + 7) / 8, 0);
    for (std::size_t v = 0; v < nv; ++v) {
        if (tile.cut[v]) encoded.cut[v / 8] |= static_cast<unsigned char>(1u << (v % 8));
    }
    encoded.cut = compress(encoded.cut);
    // The index codec may rotate triangles: leave the tile as it decodes.
    tile.triangles = decodeTriangles(encoded.triangles, nt);
    return encoded;
}

TileGeometry decodeTile(const EncodedTile& encoded) {
    const std::size_t nv = encoded.vertex_count, nt = encoded.triangle_count;
    TileGeometry tile;
    tile.cut.resize(nv);
    if (nv > 0) {
        const std::vector<unsigned char> cut = decompress(encoded.cut, "cut flags");
        if (cut.size() != (nv + 7) / 8) throw DataError("mesh tile: the cut flags are cut short");
        for (std::size_t v = 0; v < nv; ++v) tile.cut[v] = (cut[v / 8] >> (v % 8)) & 1u;
    }
    tile.vertices = decodeStream<Eigen::Vector3i>(encoded.vertices, nv, "vertices");
    if (!encoded.cut_low_bits.empty()) {  // coarse: high bits, and the cut vertices' low bits
        const std::vector<unsigned char> low = decompress(encoded.cut_low_bits, "cut vertices");
        std::size_t next = 0;
        for (std::size_t v = 0; v < nv; ++v) {
            for (int a = 0; a < 3; ++a) {
                int u = static_cast<int>(static_cast<unsigned int>(tile.vertices[v][a])
                                         << kCoarseShift);
                if (tile.cut[v]) {
                    if (next >= low.size()) {
                        throw DataError("mesh tile: the cut vertices' low bits are cut short");
                    }
                    u |= low[next++];
                }
                tile.vertices[v][a] = u;
            }
        }
    }
    tile.triangles = decodeTriangles(encoded.triangles, nt);
    for (const auto& [name, stream] : encoded.attributes) {
        tile.attributes[name] = decodeStream<float>(stream, nv, "attributes");
    }
    return tile;
}

}  // namespace lidarmesh::maps_detail
