#include "pipelines/view/browser_mesh.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <unordered_map>
#include <utility>

#include <tbb/parallel_for.h>

#include "pipelines/view/capped_nearest.hpp"

namespace lidarmesh::view {

namespace {

template <class T>
void put(std::string& out, T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.append(bytes, sizeof(T));
}

std::string encodeTile(const TriangleMesh& mesh, const std::vector<int>& triangles,
                       const std::vector<float>& error, const Eigen::Vector3d& origin) {
    // The tile's own vertices, in first-use order.
    std::map<int, std::uint32_t> local;
    std::vector<int> used;
    std::vector<std::uint32_t> indices;
    indices.reserve(triangles.size() * 3);
    for (const int t : triangles) {
        for (int c = 0; c < 3; ++c) {
            const int v = mesh.triangles[static_cast<std::size_t>(t)][c];
            auto [it, added] = local.emplace(v, static_cast<std::uint32_t>(used.size()));
            if (added) used.push_back(v);
            indices.push_back(it->second);
        }
    }
    std::string out;
    out.reserve(12 + used.size() * 16 + indices.size() * 4);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(used.size()));
    put<std::uint32_t>(out, static_cast<std::uint32_t>(triangles.size()));
    put<std::uint32_t>(out, error.empty() ? 0U : 1U);
    for (const int v : used) {
        const Eigen::Vector3d p = mesh.vertices[static_cast<std::size_t>(v)] - origin;
        for (int a = 0; a < 3; ++a) put<float>(out, static_cast<float>(p[a]));
    }
    if (!error.empty()) {
        for (const int v : used) put<float>(out, error[static_cast<std::size_t>(v)]);
    }
    for (const std::uint32_t i : indices) put<std::uint32_t>(out, i);
    return out;
}

}  // namespace

TriangleMesh clusterVertices(const TriangleMesh& mesh, double cell) {
    TriangleMesh out;
    std::unordered_map<std::uint64_t, int> cells;
    std::vector<int> cluster(mesh.vertices.size());
    std::vector<int> members;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        const Eigen::Vector3d& p = mesh.vertices[v];
        // 21 bits an axis: a 0.4 m grid spans 800 km, and a collision only merges two cells.
        std::uint64_t key = 0;
        for (int a = 0; a < 3; ++a) {
            key = (key << 21) |
                  (static_cast<std::uint64_t>(std::llround(std::floor(p[a] / cell))) & 0x1FFFFF);
        }
        auto [it, added] = cells.emplace(key, static_cast<int>(out.vertices.size()));
        if (added) {
            out.vertices.push_back(Eigen::Vector3d::Zero());
            members.push_back(0);
        }
        cluster[v] = it->second;
        out.vertices[static_cast<std::size_t>(it->second)] += p;
        ++members[static_cast<std::size_t>(it->second)];
    }
    for (std::size_t c = 0; c < out.vertices.size(); ++c) out.vertices[c] /= members[c];
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3i u(cluster[static_cast<std::size_t>(t[0])],
                                cluster[static_cast<std::size_t>(t[1])],
                                cluster[static_cast<std::size_t>(t[2])]);
        if (u[0] != u[1] && u[1] != u[2] && u[0] != u[2]) out.triangles.push_back(u);
    }
    return out;
}

Eigen::Vector3d meshOrigin(const TriangleMesh& mesh) {
    if (mesh.vertices.empty()) return Eigen::Vector3d::Zero();
    Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
    for (const auto& v : mesh.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    return ((lo + hi) / 2).array().round().matrix();
}

BrowserMesh makeBrowserLevel(const TriangleMesh& input, const TriangleMesh& mesh,
                             const CappedNearest* ground_truth, const Eigen::Vector3d& origin,
                             const BrowserMeshOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    BrowserMesh out;
    out.origin = origin;
    out.input_triangles = input.triangles.size();
    out.triangles = mesh.triangles.size();
    out.vertices = mesh.vertices.size();

    std::vector<float> error;
    if (ground_truth && ground_truth->size() > 0 && !mesh.vertices.empty()) {
        error.resize(mesh.vertices.size());
        tbb::parallel_for(std::size_t{0}, mesh.vertices.size(), [&](std::size_t i) {
            error[i] = static_cast<float>(ground_truth->distance(mesh.vertices[i]));
        });
        out.has_error = true;
    }

    // Triangles by the x-y column of their centroid.
    std::map<std::pair<long, long>, std::vector<int>> columns;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        const Eigen::Vector3d c = (mesh.vertices[static_cast<std::size_t>(tri[0])] +
                                   mesh.vertices[static_cast<std::size_t>(tri[1])] +
                                   mesh.vertices[static_cast<std::size_t>(tri[2])]) /
                                  3.0;
        columns[{std::lround(std::floor(c.x() / options.tile)),
                 std::lround(std::floor(c.y() / options.tile))}]
            .push_back(static_cast<int>(t));
    }
    out.tiles.resize(columns.size());
    std::vector<const std::vector<int>*> lists;
    for (const auto& [key, list] : columns) lists.push_back(&list);
    tbb::parallel_for(std::size_t{0}, lists.size(), [&](std::size_t i) {
        out.tiles[i] = encodeTile(mesh, *lists[i], error, out.origin);
    });
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

std::string encodePoints(const std::vector<Eigen::Vector3d>& points,
                         const Eigen::Vector3d& origin) {
    std::string out;
    out.reserve(4 + points.size() * 12);
    put<std::uint32_t>(out, static_cast<std::uint32_t>(points.size()));
    for (const auto& p : points) {
        for (int a = 0; a < 3; ++a) put<float>(out, static_cast<float>(p[a] - origin[a]));
    }
    return out;
}

}  // namespace lidarmesh::view
