#include "pipelines/view/browser_mesh.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <utility>

#include <tbb/parallel_for.h>

#include "core/kdtree.hpp"
#include "fusion/mesh_decimation.hpp"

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

BrowserMesh makeBrowserMesh(const TriangleMesh& input,
                            const std::vector<Eigen::Vector3d>& ground_truth,
                            const BrowserMeshOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    BrowserMesh out;
    out.input_triangles = input.triangles.size();
    MeshDecimationConfig config;
    config.max_error = options.max_error;
    const TriangleMesh mesh = input.empty() ? input : decimateMesh(input, config);
    out.triangles = mesh.triangles.size();
    out.vertices = mesh.vertices.size();
    if (!mesh.vertices.empty()) {
        Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
        for (const auto& v : mesh.vertices) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
        out.origin = ((lo + hi) / 2).array().round().matrix();
    }

    std::vector<float> error;
    if (!ground_truth.empty() && !mesh.vertices.empty()) {
        const KdTree3d tree(ground_truth);
        error.resize(mesh.vertices.size());
        tbb::parallel_for(std::size_t{0}, mesh.vertices.size(), [&](std::size_t i) {
            std::size_t nearest = 0;
            double d2 = 0.0;
            tree.nearest(mesh.vertices[i], nearest, d2);
            error[i] = static_cast<float>(std::sqrt(d2));
        });
        out.has_error = true;
        for (const float e : error) out.error_max = std::max(out.error_max, double(e));
    }

    // Triangles by the x-y column of their centroid.
    std::map<std::pair<long, long>, std::vector<int>> columns;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        const Eigen::Vector3d c = (mesh.vertices[static_cast<std::size_t>(tri[0])] +
                                   mesh.vertices[static_cast<std::size_t>(tri[1])] +
                                   mesh.vertices[static_cast<std::size_t>(tri[2])]) / 3.0;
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
    out.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
