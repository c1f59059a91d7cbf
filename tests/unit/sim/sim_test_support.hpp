#pragma once
// Helpers of the simulator tests: small configurations, analytic scenes, and an independent
// point-to-mesh distance (a uniform grid of triangles and Ericson's closest-point test).

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/triangle_mesh.hpp"
#include "sim/simulation_config.hpp"

namespace lidarmesh::sim_test {

using sim::SimulationConfig;

// A configuration that simulates in a fraction of a second.
inline SimulationConfig quickConfig(const std::string& world, const std::string& sensor,
                                    int frames) {
    SimulationConfig c;
    c.world = world;
    c.sensor = sensor;
    c.frames = frames;
    c.ground_truth.spacing = 0.25;
    c.ground_truth.dense_every = 0;
    return c;
}

// A town of small blocks and low buildings: a third of the default city's triangles, for tests
// that need a city but not its size.
inline SimulationConfig quickCity(int frames) {
    SimulationConfig c = quickConfig("city", "hdl64", frames);
    c.city.block_length = 60.0;
    c.city.block_depth = 60.0;
    c.city.building_depth = 10.0;
    c.city.max_floors = 3;
    return c;
}

// A quad a b c d (counter-clockwise seen from where its normal points).
inline TriangleMesh quadMesh(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
    TriangleMesh m;
    m.vertices = {a, b, c, d};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

// The plane x = distance, facing -x, 2 * half wide and high.
inline TriangleMesh wallAt(double distance, double half = 50.0) {
    return quadMesh({distance, half, -half}, {distance, -half, -half}, {distance, -half, half},
                    {distance, half, half});
}

// Ericson, "Real-Time Collision Detection" (2005), 5.1.5: the point of triangle abc closest to p.
inline Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                         const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    const Eigen::Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    }
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

// Distance from points to a mesh: triangles binned by bounding box into cubes of `cell`.
class MeshDistance {
public:
    MeshDistance(const TriangleMesh& mesh, double cell) : mesh_(mesh), cell_(cell) {
        for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
            Eigen::Vector3d lo = mesh.vertices[mesh.triangles[i][0]], hi = lo;
            for (int k = 1; k < 3; ++k) {
                lo = lo.cwiseMin(mesh.vertices[mesh.triangles[i][k]]);
                hi = hi.cwiseMax(mesh.vertices[mesh.triangles[i][k]]);
            }
            const Key a = keyOf(lo), b = keyOf(hi);
            // A huge triangle (the ground) goes to a list that every query checks.
            if ((std::get<0>(b) - std::get<0>(a) + 1.0) * (std::get<1>(b) - std::get<1>(a) + 1.0) *
                    (std::get<2>(b) - std::get<2>(a) + 1.0) >
                4096.0) {
                large_.push_back(i);
                continue;
            }
            for (long x = std::get<0>(a); x <= std::get<0>(b); ++x) {
                for (long y = std::get<1>(a); y <= std::get<1>(b); ++y) {
                    for (long z = std::get<2>(a); z <= std::get<2>(b); ++z) {
                        grid_[{x, y, z}].push_back(i);
                    }
                }
            }
        }
    }

    // Distance to the nearest triangle whose cell neighbourhood contains p; +inf if none
    // (then p is at least `cell` from the mesh).
    double operator()(const Eigen::Vector3d& p) const {
        double best = std::numeric_limits<double>::infinity();
        auto test = [&](std::size_t i) {
            const auto& t = mesh_.triangles[i];
            const Eigen::Vector3d q = closestOnTriangle(p, mesh_.vertices[t[0]],
                                                        mesh_.vertices[t[1]], mesh_.vertices[t[2]]);
            best = std::min(best, (q - p).norm());
        };
        for (const std::size_t i : large_) test(i);
        const Key k = keyOf(p);
        for (long dx = -1; dx <= 1; ++dx) {
            for (long dy = -1; dy <= 1; ++dy) {
                for (long dz = -1; dz <= 1; ++dz) {
                    const auto it =
                        grid_.find({std::get<0>(k) + dx, std::get<1>(k) + dy, std::get<2>(k) + dz});
                    if (it == grid_.end()) continue;
                    for (const std::size_t i : it->second) test(i);
                }
            }
        }
        return best;
    }

private:
    using Key = std::tuple<long, long, long>;
    Key keyOf(const Eigen::Vector3d& p) const {
        return {static_cast<long>(std::floor(p.x() / cell_)),
                static_cast<long>(std::floor(p.y() / cell_)),
                static_cast<long>(std::floor(p.z() / cell_))};
    }
    const TriangleMesh& mesh_;
    double cell_;
    struct KeyHash {
        std::size_t operator()(const Key& k) const {
            return std::hash<long>()(std::get<0>(k) * 73856093L ^ std::get<1>(k) * 19349663L ^
                                     std::get<2>(k) * 83492791L);
        }
    };
    std::unordered_map<Key, std::vector<std::size_t>, KeyHash> grid_;
    std::vector<std::size_t> large_;
};

template <class T>
double mean(const std::vector<T>& x) {
    double s = 0.0;
    for (const auto& v : x) s += v;
    return s / static_cast<double>(x.size());
}

template <class T>
double stddev(const std::vector<T>& x) {
    const double m = mean(x);
    double s = 0.0;
    for (const auto& v : x) s += (v - m) * (v - m);
    return std::sqrt(s / static_cast<double>(x.size() - 1));
}

}  // namespace lidarmesh::sim_test
