#pragma once
// Shared by the meshing, fusion and map tests: small simulated sequences, synthetic walls,
// uniform samples of a mesh's surface, exact distances to a reference mesh, and a count of
// the sheets a mesh has along a line.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "core/point_cloud.hpp"
#include "core/scan.hpp"
#include "core/se3.hpp"
#include "core/triangle_mesh.hpp"
#include "fusion/detail/surface_index.hpp"
#include "normals/range_image_normals.hpp"
#include "raycast/embree_scene.hpp"
#include "sim/simulator.hpp"

namespace lidarmesh::test {

// A few scans of the simulated city, cheap enough for CI: every `step`-th frame from `first`,
// an HDL-64 with 1024 firings a turn and returns up to `max_range`; normals from the range
// image (as the pipeline computes them); poses are the ground truth.
struct SimScans {
    std::vector<Scan> scans;  // sensor frame, with normals
    std::vector<SE3> poses;   // ground truth, sensor to world
    TriangleMesh world;       // the static world mesh
};

inline SimScans cityScans(int count, int step = 1, int first = 0, double max_range = 25.0) {
    sim::SimulationConfig config;
    config.world = "city";
    config.sensor = "hdl64";
    config.frames = first + count * step + 1;
    config.lidar.azimuth_steps = 1024;
    config.lidar.max_range = max_range;
    config.ground_truth.enabled = false;
    const sim::Simulator simulator(config);
    const RangeImageNormals normals{RangeImageNormals::Config{}};
    SimScans out;
    for (int k = 0; k < count; ++k) {
        const auto i = static_cast<std::size_t>(first + k * step);
        Scan scan = simulator.frame(i).scan;
        normals.compute(scan);
        out.scans.push_back(std::move(scan));
        out.poses.push_back(simulator.sensorPose(simulator.frameTime(i)));
    }
    out.world = simulator.world().static_mesh;
    return out;
}

inline PointCloud worldCloud(const SimScans& s) {
    PointCloud cloud;
    for (std::size_t k = 0; k < s.scans.size(); ++k) {
        for (std::size_t i = 0; i < s.scans[k].size(); ++i) {
            cloud.points.push_back(s.poses[k] * s.scans[k].points[i]);
            cloud.normals.push_back(s.poses[k].rotation() * s.scans[k].normals[i]);
        }
    }
    return cloud;
}

// A scan of the wall x = wall_x (y in [y0, y1], z in [0, height]) from `origin`: a grid of
// points `spacing` apart within `range` of the sensor, `noise` metres of Gaussian noise along
// x, normals towards the sensor (-x). The scan is in the world frame (identity pose).
inline Scan wallScan(const Eigen::Vector3d& origin, double wall_x, double y0, double y1,
                     double height, double range, double spacing, double noise, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> gauss(0.0, noise);
    Scan scan;
    scan.origin = origin;
    for (double y = y0; y <= y1 + 1e-9; y += spacing) {
        for (double z = 0.0; z <= height + 1e-9; z += spacing) {
            const Eigen::Vector3d p(wall_x + (noise > 0 ? gauss(rng) : 0.0), y, z);
            if ((p - origin).norm() > range) continue;
            scan.points.push_back(p);
            scan.normals.emplace_back(-1.0, 0.0, 0.0);
        }
    }
    return scan;
}

// About one point per spacing^2 of surface, uniformly on the triangles.
inline std::vector<Eigen::Vector3d> sampleSurface(const TriangleMesh& mesh, double spacing,
                                                  unsigned seed = 1) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<Eigen::Vector3d> out;
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d a = mesh.vertices[t[0]], b = mesh.vertices[t[1]],
                              c = mesh.vertices[t[2]];
        const double expected = 0.5 * (b - a).cross(c - a).norm() / (spacing * spacing);
        auto n = static_cast<int>(std::floor(expected));
        if (u01(rng) < expected - n) ++n;
        for (int k = 0; k < n; ++k) {
            double r1 = u01(rng), r2 = u01(rng);
            if (r1 + r2 > 1.0) {
                r1 = 1.0 - r1;
                r2 = 1.0 - r2;
            }
            out.push_back(a + r1 * (b - a) + r2 * (c - a));
        }
    }
    return out;
}

// Exact distances from points to a reference mesh, capped at `cap` (farther = cap). Only
// reference triangles near the queries' bounding box are indexed.
inline std::vector<double> distancesToMesh(const std::vector<Eigen::Vector3d>& points,
                                           const TriangleMesh& reference, double cap) {
    std::vector<double> out(points.size(), cap);
    if (points.empty()) return out;
    Eigen::Vector3d lo = points.front(), hi = lo;
    for (const auto& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    lo.array() -= cap;
    hi.array() += cap;
    std::vector<int> ids;
    for (std::size_t i = 0; i < reference.triangles.size(); ++i) {
        const auto& t = reference.triangles[i];
        Eigen::Vector3d a = reference.vertices[t[0]], b = a;
        for (int k = 1; k < 3; ++k) {
            a = a.cwiseMin(reference.vertices[t[k]]);
            b = b.cwiseMax(reference.vertices[t[k]]);
        }
        if ((a.array() <= hi.array()).all() && (b.array() >= lo.array()).all()) {
            ids.push_back(static_cast<int>(i));
        }
    }
    const fusion_detail::SurfaceIndex index(reference, ids, cap, lo, hi);
    for (std::size_t i = 0; i < points.size(); ++i) {
        index.forEachNear(points[i], [&](int id) {
            const auto& t = reference.triangles[id];
            const Eigen::Vector3d q = fusion_detail::closestPointOnTriangle(
                points[i], reference.vertices[t[0]], reference.vertices[t[1]],
                reference.vertices[t[2]]);
            out[i] = std::min(out[i], (q - points[i]).norm());
        });
    }
    return out;
}

inline double fractionBelow(const std::vector<double>& values, double threshold) {
    if (values.empty()) return 0.0;
    const auto n =
        std::count_if(values.begin(), values.end(), [&](double v) { return v <= threshold; });
    return static_cast<double>(n) / static_cast<double>(values.size());
}

inline double quantile(std::vector<double> values, double q) {
    if (values.empty()) return 0.0;
    const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + k, values.end());
    return values[k];
}

// How many surfaces of `mesh` the segment origin + t * direction, t in [0, 1], crosses.
inline int sheetsAlong(const EmbreeScene& scene, const Eigen::Vector3d& origin,
                       const Eigen::Vector3d& direction) {
    int sheets = 0;
    double t = 0.0;
    std::vector<RayHit> hits;
    while (t < 1.0 && sheets < 100) {
        scene.intersect({origin}, {direction}, t, 1.0, hits);
        if (!hits[0].hit()) break;
        ++sheets;
        t = hits[0].t + 1e-4 / direction.norm();
    }
    return sheets;
}

}  // namespace lidarmesh::test
