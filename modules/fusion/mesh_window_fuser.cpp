#include "fusion/mesh_window_fuser.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "fusion/detail/surface_index.hpp"
#include "fusion/mesh_decimation.hpp"

namespace lidarmesh {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Per triangle, the mean "view_distance" of its vertices; `missing` without the attribute.
std::vector<double> triangleViews(const TriangleMesh& mesh, double missing) {
    std::vector<double> views(mesh.triangles.size(), missing);
    const auto it = mesh.vertex_attributes.find("view_distance");
    if (it == mesh.vertex_attributes.end()) return views;
    const std::vector<double>& v = it->second;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const auto& t = mesh.triangles[i];
        views[i] = (v[t[0]] + v[t[1]] + v[t[2]]) / 3.0;
    }
    return views;
}

Eigen::Vector3d centroid(const TriangleMesh& mesh, int i) {
    const auto& t = mesh.triangles[i];
    return (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
}

// Keeps the triangles whose flag is set (with their normals); vertices stay.
void keepTriangles(TriangleMesh& mesh, const std::vector<char>& keep) {
    const bool normals = mesh.triangle_normals.size() == mesh.triangles.size();
    std::size_t j = 0;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        if (!keep[i]) continue;
        mesh.triangles[j] = mesh.triangles[i];
        if (normals) mesh.triangle_normals[j] = mesh.triangle_normals[i];
        ++j;
    }
    mesh.triangles.resize(j);
    if (normals) mesh.triangle_normals.resize(j);
}

template <class F>
void parallelFor(std::size_t n, F&& f) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 2048),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i < r.end(); ++i) f(i);
                      });
}

// Appends `window` to `global` with the reference's duplicate removal: a window vertex
// bit-identical to a global vertex (or to an earlier window vertex) becomes that vertex, and a
// window triangle that then repeats a triangle's vertex set (in any order) or collapses to an
// edge is dropped. Only global vertices inside the window's bounding box can be identical, so
// the work stays proportional to the window, not to the global mesh.
void appendWithoutDuplicates(TriangleMesh& global, const TriangleMesh& window,
                             const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    struct Key {
        std::array<std::uint64_t, 3> bits;
        bool operator==(const Key& o) const { return bits == o.bits; }
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const {
            std::size_t h = 1469598103934665603ULL;
            for (const auto b : k.bits) h = (h ^ static_cast<std::size_t>(b)) * 1099511628211ULL;
            return h;
        }
    };
    auto keyOf = [](const Eigen::Vector3d& v) {
        Key k;
        std::memcpy(k.bits.data(), v.data(), sizeof(k.bits));
        return k;
    };
    auto inside = [&](const Eigen::Vector3d& v) {
        return (v.array() >= lo.array()).all() && (v.array() <= hi.array()).all();
    };
    std::unordered_map<Key, int, KeyHash> index;
    for (std::size_t i = 0; i < global.vertices.size(); ++i) {
        if (inside(global.vertices[i]))
            index.emplace(keyOf(global.vertices[i]), static_cast<int>(i));
    }
    const int old_count = static_cast<int>(global.vertices.size());
    std::vector<int> remap(window.vertices.size());
    std::vector<int> added;  // window vertices that become new global vertices
    std::vector<char> shared(global.vertices.size(), 0);
    bool any_shared = false;
    for (std::size_t i = 0; i < window.vertices.size(); ++i) {
        const auto [it, inserted] =
            index.emplace(keyOf(window.vertices[i]), old_count + static_cast<int>(added.size()));
        if (inserted) added.push_back(static_cast<int>(i));
        remap[i] = it->second;
        if (!inserted && it->second < old_count) shared[it->second] = any_shared = true;
    }

    // Triangles can only repeat where they share vertices.
    struct TriHash {
        std::size_t operator()(const Eigen::Vector3i& t) const {
            return static_cast<std::size_t>(t[0]) * 73856093u ^
                   static_cast<std::size_t>(t[1]) * 19349669u ^
                   static_cast<std::size_t>(t[2]) * 83492791u;
        }
    };
    struct TriEq {
        bool operator()(const Eigen::Vector3i& a, const Eigen::Vector3i& b) const { return a == b; }
    };
    auto sorted = [](Eigen::Vector3i t) {
        std::sort(t.data(), t.data() + 3);
        return t;
    };
    std::unordered_set<Eigen::Vector3i, TriHash, TriEq> seen;
    if (any_shared) {
        for (const auto& t : global.triangles) {
            if (shared[t[0]] || shared[t[1]] || shared[t[2]]) seen.insert(sorted(t));
        }
    }

    const bool vertex_normals = global.vertex_normals.size() == global.vertices.size() &&
                                window.vertex_normals.size() == window.vertices.size();
    const bool triangle_normals = global.triangle_normals.size() == global.triangles.size() &&
                                  window.triangle_normals.size() == window.triangles.size();
    for (const int i : added) global.vertices.push_back(window.vertices[i]);
    if (vertex_normals) {
        for (const int i : added) global.vertex_normals.push_back(window.vertex_normals[i]);
    } else {
        global.vertex_normals.clear();
    }
    for (auto& [name, values] : global.vertex_attributes) {
        const auto it = window.vertex_attributes.find(name);
        for (const int i : added)
            values.push_back(it == window.vertex_attributes.end() ? 0.0 : it->second[i]);
    }
    for (const auto& [name, values] : window.vertex_attributes) {
        if (global.vertex_attributes.count(name)) continue;
        auto& mine = global.vertex_attributes[name];
        mine.assign(static_cast<std::size_t>(old_count), 0.0);
        for (const int i : added) mine.push_back(values[i]);
    }
    const bool may_repeat = any_shared || added.size() < window.vertices.size();
    for (std::size_t i = 0; i < window.triangles.size(); ++i) {
        const auto& t = window.triangles[i];
        const Eigen::Vector3i r(remap[t[0]], remap[t[1]], remap[t[2]]);
        const Eigen::Vector3i key = sorted(r);
        if (key[0] == key[1] || key[1] == key[2]) continue;
        if (may_repeat && !seen.insert(key).second) continue;
        global.triangles.push_back(r);
        if (triangle_normals) global.triangle_normals.push_back(window.triangle_normals[i]);
    }
    if (!triangle_normals) global.triangle_normals.clear();
}

}  // namespace

void MeshWindowFuser::fuse(TriangleMesh& global, const TriangleMesh& window_in) const {
    if (window_in.empty()) return;
    MeshDecimationConfig decimation;
    decimation.max_error = config_.max_error;
    TriangleMesh window = config_.max_error > 0.0 ? decimateMesh(window_in, decimation) : window_in;
    if (window.triangle_normals.size() != window.triangles.size()) window.computeTriangleNormals();
    if (global.triangle_normals.size() != global.triangles.size()) global.computeTriangleNormals();

    // The window's bounding box, grown by the merge distance: nothing outside it can overlap.
    const double d = config_.distance;
    Eigen::Vector3d lo = window.vertices.front(), hi = lo;
    for (const auto& v : window.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    lo.array() -= d;
    hi.array() += d;

    if (config_.merge != "none" && !global.empty()) {
        const double cos_max = std::cos(config_.normal_angle * M_PI / 180.0);
        // A centroid beyond the edge of the other surface is not over it: the clip follows the
        // other window's boundary to within this.
        const double lateral = 0.2 * d;
        const bool by_view = config_.merge == "nearest_view";
        // Without views (first_window, or no attribute) the global mesh wins every overlap.
        const std::vector<double> new_view = triangleViews(window, kInf);
        const std::vector<double> old_view = triangleViews(global, 0.0);

        // The global triangles that can overlap the window at all.
        std::vector<int> old_ids;
        for (std::size_t i = 0; i < global.triangles.size(); ++i) {
            const auto& t = global.triangles[i];
            Eigen::Vector3d a = global.vertices[t[0]], b = a;
            for (int k = 1; k < 3; ++k) {
                a = a.cwiseMin(global.vertices[t[k]]);
                b = b.cwiseMax(global.vertices[t[k]]);
            }
            if ((a.array() <= hi.array()).all() && (b.array() >= lo.array()).all()) {
                old_ids.push_back(static_cast<int>(i));
            }
        }

        // Each triangle is judged against the nearest triangle of the other mesh that is the
        // same surface (within `distance`, normals within `normal_angle`), so views are
        // compared at one place and the hand-over between two windows leaves no gap.
        // 1. A new triangle over old surface that was seen at least as closely goes.
        std::vector<char> keep_new(window.triangles.size(), 1);
        {
            const fusion_detail::SurfaceIndex old_index(global, old_ids, d, lo, hi);
            parallelFor(window.triangles.size(), [&](std::size_t t) {
                const int g = old_index.nearest(centroid(window, static_cast<int>(t)),
                                                window.triangle_normals[t], cos_max, lateral);
                if (g >= 0 && (!by_view || old_view[g] <= new_view[t])) keep_new[t] = 0;
            });
        }
        // 2. An old triangle under a kept new triangle seen more closely goes.
        std::vector<char> keep_old(global.triangles.size(), 1);
        if (by_view) {
            std::vector<int> kept_ids;
            for (std::size_t t = 0; t < keep_new.size(); ++t) {
                if (keep_new[t]) kept_ids.push_back(static_cast<int>(t));
            }
            const fusion_detail::SurfaceIndex new_index(window, kept_ids, d, lo, hi);
            parallelFor(old_ids.size(), [&](std::size_t k) {
                const int g = old_ids[k];
                const int t = new_index.nearest(centroid(global, g), global.triangle_normals[g],
                                                cos_max, lateral);
                if (t >= 0 && new_view[t] < old_view[g]) keep_old[g] = 0;
            });
        }
        keepTriangles(global, keep_old);
        keepTriangles(window, keep_new);
        window.removeUnreferencedVertices();
    }
    global.removeUnreferencedVertices();
    appendWithoutDuplicates(global, window, lo, hi);
}

}  // namespace lidarmesh
