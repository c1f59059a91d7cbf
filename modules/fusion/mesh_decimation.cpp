#include "fusion/mesh_decimation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <unordered_map>

#include <meshoptimizer.h>
#include <tbb/parallel_for.h>

#include "core/radix_sort.hpp"
#include "fusion/detail/surface_samples.hpp"

namespace lidarmesh {

namespace {

// Halvings of the target before a tile is kept as it was.
constexpr int kMaxAttempts = 6;
constexpr double kMinSplitTile = 1.0;  // metres: the smallest quarter a kept tile splits into

// SplitMix64's finaliser (Steele et al., OOPSLA 2014): every input bit moves every output bit.
std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// The triangle's indices rotated so that the smallest comes first (same winding): two copies
// of one triangle compare equal, its flipped twin (the other face of a thin wall) does not.
std::array<int, 3> canonical(const Eigen::Vector3i& t) {
    int k = 0;
    if (t[1] < t[k]) k = 1;
    if (t[2] < t[k]) k = 2;
    return {t[k], t[(k + 1) % 3], t[(k + 2) % 3]};
}

// A 64-bit hash of a position's bits (-0.0 as +0.0, which compares equal to it).
std::uint64_t positionHash(const Eigen::Vector3d& v) {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (int k = 0; k < 3; ++k) {
        const double x = v[k] == 0.0 ? 0.0 : v[k];
        std::uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        h = mix(h ^ bits);
    }
    return h;
}

std::uint64_t cornersHash(const std::array<int, 3>& t) {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL;
    for (const int v : t) h = mix(h ^ static_cast<std::uint32_t>(v));
    return h;
}

// Each listed index's first copy: the first index, in the order listed, with the same hash
// that same(a, b) says it equals (itself if none before it); -1 for indices not listed. By a
// stable radix sort on the hash, so a run of equal hashes keeps the order listed.
template <class Same>
std::vector<int> firstCopies(std::vector<std::pair<std::uint64_t, int>> pairs, std::size_t size,
                             Same same) {
    radixSort(pairs, [](const std::pair<std::uint64_t, int>& e) { return e.first; });
    std::vector<int> first_of(size, -1);
    for (std::size_t first = 0; first < pairs.size();) {
        std::size_t last = first + 1;
        while (last < pairs.size() && pairs[last].first == pairs[first].first) ++last;
        for (std::size_t k = first; k < last; ++k) {
            std::size_t j = first;
            while (!same(pairs[j].second, pairs[k].second)) ++j;  // stops at k at the latest
            first_of[pairs[k].second] = pairs[j].second;
        }
        first = last;
    }
    return first_of;
}

void recomputeNormals(TriangleMesh& mesh, bool vertex_normals) {
    mesh.computeTriangleNormals();
    if (vertex_normals) {
        mesh.computeVertexNormals();
    } else {
        mesh.vertex_normals.clear();
    }
}

}  // namespace

TriangleMesh weldVertices(const TriangleMesh& mesh) {
    // By hashes sorted rather than hash tables: a tile batch welds ~1 M vertices, and
    // node-based tables of them were 113 MB of a realtime.yaml run's peak heap; a radix sort of
    // (hash, index) takes 16 bytes each, and beat sorting the positions themselves 3 to 1. Equal
    // positions have equal hashes and end adjacent, lowest index first (the sort is stable), so
    // each vertex maps to its first copy as a table of first occurrences would map it; within a
    // run of equal hashes positions are compared exactly. (+0.0 and -0.0 are one position.)
    const std::size_t n = mesh.vertices.size();
    const auto& p = mesh.vertices;
    std::vector<std::pair<std::uint64_t, int>> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = {positionHash(p[i]), static_cast<int>(i)};
    const std::vector<int> remap =
        firstCopies(std::move(order), n, [&p](int a, int b) { return p[a] == p[b]; });
    std::vector<bool> keep(n, false);
    for (std::size_t v = 0; v < n; ++v) keep[v] = remap[v] == static_cast<int>(v);
    // The triangles' first copies, in their order: the same by hash of their welded corners
    // (canonical rotation), then exactly, lowest index first.
    std::vector<std::array<int, 3>> welded(mesh.triangles.size());
    std::vector<std::pair<std::uint64_t, int>> candidates;
    candidates.reserve(mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const auto& t = mesh.triangles[i];
        const Eigen::Vector3i w(remap[t[0]], remap[t[1]], remap[t[2]]);
        if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
        welded[i] = canonical(w);
        candidates.emplace_back(cornersHash(welded[i]), static_cast<int>(i));
    }
    const std::vector<int> first_copy =
        firstCopies(candidates, mesh.triangles.size(),
                    [&welded](int a, int b) { return welded[a] == welded[b]; });
    TriangleMesh out = mesh;
    out.triangles.clear();
    out.triangle_normals.clear();
    for (const auto& [hash, i] : candidates) {
        if (first_copy[i] != i) continue;
        const auto& t = mesh.triangles[i];
        out.triangles.emplace_back(remap[t[0]], remap[t[1]], remap[t[2]]);
    }
    out.keepVertices(keep);
    out.removeUnreferencedVertices();
    if (!mesh.triangle_normals.empty()) out.computeTriangleNormals();
    return out;
}

double sampledDistance(const TriangleMesh& from, const TriangleMesh& to, double limit) {
    if (from.triangles.empty()) return 0.0;
    if (to.triangles.empty()) return std::numeric_limits<double>::infinity();
    const std::vector<Eigen::Vector3d> samples =
        fusion_detail::surfaceSamples(from, fusion_detail::MeshParts(from), nullptr, {});
    Eigen::Vector3d lo = samples.front(), hi = samples.front();
    for (const auto& p : samples) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return fusion_detail::farthestSample(samples, fusion_detail::distanceIndex(to, limit, lo, hi));
}

namespace {

// One tile's simplification: the triangles `tris` of `mesh` (global indices) decimated on their
// own, their open borders - the tile's cut included - locked; the result in global indices.
struct TileResult {
    std::vector<Eigen::Vector3i> triangles;
    double error = 0.0;
    int attempts = 0;
    bool over_bound = false;  // every simplification exceeded the bound: kept as it was
    std::size_t tiles = 1, tiles_kept = 0;  // the tile, or the quarters it was split into
};

TileResult decimateSingleTile(const TriangleMesh& mesh, const std::vector<int>& tris,
                              double max_error) {
    TileResult result;
    TriangleMesh local;
    std::unordered_map<int, int> local_of;
    std::vector<int> global_of;
    for (const int t : tris) {
        Eigen::Vector3i lt;
        for (int k = 0; k < 3; ++k) {
            const int g = mesh.triangles[t][k];
            const auto [it, inserted] = local_of.emplace(g, static_cast<int>(global_of.size()));
            if (inserted) {
                global_of.push_back(g);
                local.vertices.push_back(mesh.vertices[g]);
            }
            lt[k] = it->second;
        }
        local.triangles.push_back(lt);
    }
    for (const int t : tris) result.triangles.push_back(mesh.triangles[t]);
    // Float positions about the tile's first vertex: kilometres from the origin, float
    // coordinates would carry millimetre steps into the error.
    const Eigen::Vector3d origin = local.vertices.front();
    std::vector<float> positions(3 * local.vertices.size());
    for (std::size_t i = 0; i < local.vertices.size(); ++i) {
        const Eigen::Vector3f p = (local.vertices[i] - origin).cast<float>();
        std::copy(p.data(), p.data() + 3, positions.begin() + 3 * i);
    }
    std::vector<unsigned> indices(3 * local.triangles.size());
    for (std::size_t i = 0; i < local.triangles.size(); ++i) {
        for (int k = 0; k < 3; ++k)
            indices[3 * i + k] = static_cast<unsigned>(local.triangles[i][k]);
    }
    const float scale =
        meshopt_simplifyScale(positions.data(), local.vertices.size(), 3 * sizeof(float));
    if (!(scale > 0.0F)) return result;
    std::vector<unsigned> out(indices.size());
    // What the attempts share: the tile's parts, its box (which holds every sample of both
    // meshes, the candidates' vertices being the tile's own) and its index, built once.
    const fusion_detail::MeshParts local_parts(local);
    const bool skip_shared = fusion_detail::MeshParts::fits(local.vertices.size());
    Eigen::Vector3d lo = local.vertices.front(), hi = lo;
    for (const auto& p : local.vertices) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    std::unique_ptr<fusion_detail::SurfaceIndex> local_index;
    const std::vector<bool> every_vertex(local.vertices.size(), true);
    TriangleMesh candidate;
    candidate.vertices = local.vertices;
    // Half the bound first: meshoptimizer's quadric error at the bound itself gave a result
    // beyond it in 193 of 219 tiles (mesh_decimation.hpp), a simplification and a check wasted.
    double target = 0.5 * max_error;
    for (int attempt = 0; attempt < kMaxAttempts; ++attempt, target *= 0.5) {
        ++result.attempts;
        const std::size_t count = meshopt_simplify(
            out.data(), indices.data(), indices.size(), positions.data(), local.vertices.size(),
            3 * sizeof(float), 0, static_cast<float>(target / scale), meshopt_SimplifyLockBorder,
            nullptr);
        if (count == indices.size()) return result;  // nothing to collapse at this target
        candidate.triangles.clear();
        std::vector<bool> kept(local.vertices.size(), false);
        for (std::size_t i = 0; i + 2 < count; i += 3) {
            candidate.triangles.emplace_back(static_cast<int>(out[i]), static_cast<int>(out[i + 1]),
                                             static_cast<int>(out[i + 2]));
            for (std::size_t k = 0; k < 3; ++k) kept[out[i + k]] = true;
        }
        // The symmetric sampled distance; samples on both meshes (kept vertices, edges and
        // triangles) are 0 and left out. A sample beyond max_error rejects the candidate, so
        // the search stops there.
        const fusion_detail::MeshParts candidate_parts(candidate);
        const double there = fusion_detail::farthestSample(
            fusion_detail::surfaceSamples(local, local_parts,
                                          skip_shared ? &candidate_parts : nullptr, kept),
            fusion_detail::distanceIndex(candidate, max_error, lo, hi));
        if (there > max_error) continue;
        if (!local_index) {
            local_index = std::make_unique<fusion_detail::SurfaceIndex>(
                fusion_detail::distanceIndex(local, max_error, lo, hi));
        }
        const double back = fusion_detail::farthestSample(
            fusion_detail::surfaceSamples(candidate, candidate_parts,
                                          skip_shared ? &local_parts : nullptr, every_vertex),
            *local_index);
        const double error = std::max(there, back);
        if (error > max_error) continue;
        result.triangles.clear();
        for (const auto& t : candidate.triangles) {
            result.triangles.emplace_back(global_of[t[0]], global_of[t[1]], global_of[t[2]]);
        }
        result.error = error;
        return result;
    }
    result.over_bound = true;
    result.tiles_kept = 1;
    return result;
}

Eigen::Vector2d centroidXY(const TriangleMesh& mesh, int t) {
    const auto& tri = mesh.triangles[t];
    return ((mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0)
        .head<2>();
}

// A tile no simplification could keep within the bound is split into its four quarters,
// each decimated on its own (the cuts between them locked), down to kMinSplitTile: the fold
// or speck that defeats the quadrics then keeps a square metre or two undecimated, not the
// 64 m^2 of its tile (90-frame simulated city, realtime.yaml: 1 tile of 172 failed; split,
// its quarters decimated to 869,587 triangles in all against 871,353 keeping it whole).
TileResult decimateTile(const TriangleMesh& mesh, const std::vector<int>& tris, double max_error,
                        const Eigen::Vector2d& corner, double size) {
    TileResult result = decimateSingleTile(mesh, tris, max_error);
    if (!result.over_bound || size * 0.5 < kMinSplitTile) return result;
    const double half = size * 0.5;
    std::array<std::vector<int>, 4> quarters;
    for (const int t : tris) {
        const Eigen::Vector2d c = centroidXY(mesh, t) - corner;
        const int qx = c.x() >= half ? 1 : 0, qy = c.y() >= half ? 1 : 0;
        quarters[2 * qy + qx].push_back(t);
    }
    TileResult split;
    split.tiles = 0;
    for (int q = 0; q < 4; ++q) {
        if (quarters[q].empty()) continue;
        const Eigen::Vector2d sub = corner + half * Eigen::Vector2d(q % 2, q / 2);
        const TileResult part = decimateTile(mesh, quarters[q], max_error, sub, half);
        split.triangles.insert(split.triangles.end(), part.triangles.begin(), part.triangles.end());
        split.error = std::max(split.error, part.error);
        split.attempts = std::max({split.attempts, part.attempts, result.attempts});
        split.tiles += part.tiles;
        split.tiles_kept += part.tiles_kept;
    }
    split.over_bound = split.tiles_kept > 0;
    return split;
}

}  // namespace

TriangleMesh decimateMesh(const TriangleMesh& mesh, const MeshDecimationConfig& config,
                          MeshDecimationReport* report) {
    MeshDecimationReport r;
    r.input_vertices = mesh.vertices.size();
    r.input_triangles = mesh.triangles.size();
    const bool vertex_normals = mesh.vertex_normals.size() == mesh.vertices.size();
    TriangleMesh out = weldVertices(mesh);
    r.welded_vertices = out.vertices.size();
    if (config.max_error > 0.0 && !out.triangles.empty()) {
        // Triangles by the tile (a column over x, y) of their centroid, tiles in key order.
        // Columns, not cubes: a cube's floor would cut the road plane (noise puts every
        // other triangle's centroid on the other side) into two tiles, each with the other's
        // triangles as holes to lock.
        std::map<std::array<int, 2>, std::vector<int>> tiles;
        for (std::size_t i = 0; i < out.triangles.size(); ++i) {
            const Eigen::Vector2d c = centroidXY(out, static_cast<int>(i)) / config.tile;
            tiles[{static_cast<int>(std::floor(c.x())), static_cast<int>(std::floor(c.y()))}]
                .push_back(static_cast<int>(i));
        }
        std::vector<std::pair<Eigen::Vector2d, const std::vector<int>*>> lists;
        for (const auto& [key, tris] : tiles) {
            lists.emplace_back(config.tile * Eigen::Vector2d(key[0], key[1]), &tris);
        }
        std::vector<TileResult> results(lists.size());
        tbb::parallel_for(std::size_t{0}, lists.size(), [&](std::size_t i) {
            results[i] =
                decimateTile(out, *lists[i].second, config.max_error, lists[i].first, config.tile);
        });
        out.triangles.clear();
        for (const TileResult& t : results) {
            out.triangles.insert(out.triangles.end(), t.triangles.begin(), t.triangles.end());
            r.measured_error = std::max(r.measured_error, t.error);
            r.attempts = std::max(r.attempts, t.attempts);
            r.tiles += t.tiles;
            r.tiles_kept += t.tiles_kept;
        }
        out.triangle_normals.clear();
        out.removeUnreferencedVertices();
    }
    recomputeNormals(out, vertex_normals);
    r.output_vertices = out.vertices.size();
    r.output_triangles = out.triangles.size();
    if (report) *report = r;
    return out;
}

}  // namespace lidarmesh
