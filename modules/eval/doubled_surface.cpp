#include "eval/doubled_surface.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/error.hpp"
#include "raycast/embree_scene.hpp"

namespace lidarmesh {

namespace {

constexpr std::size_t kChunk = std::size_t{1} << 18;  // samples whose rays are held at once
constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d triangleNormal(const TriangleMesh& mesh, std::size_t tri) {
    const Eigen::Vector3i& t = mesh.triangles[tri];
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    return (b - a).cross(c - a).normalized();
}

double meshArea(const TriangleMesh& mesh) {
    double area = 0.0;
    for (const Eigen::Vector3i& t : mesh.triangles) {
        const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
        const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(t[1])];
        const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(t[2])];
        area += 0.5 * (b - a).cross(c - a).norm();
    }
    return area;
}

}  // namespace

DoubledSurface evaluateDoubledSurface(const TriangleMesh& mesh, const MapMetricsConfig& config) {
    if (!(config.ghost_density > 0.0)) {
        throw ConfigError("doubled surface: ghost_density must be > 0 samples per m^2, not " +
                          std::to_string(config.ghost_density));
    }
    mesh.validate("mesh of the doubled-surface figure");
    DoubledSurface out;
    out.mesh_area = meshArea(mesh);
    if (!(out.mesh_area > 0.0)) return out;
    const auto count = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::llround(config.ghost_density * out.mesh_area)));
    std::vector<std::size_t> triangle;
    const std::vector<Eigen::Vector3d> samples =
        sampleMeshUniformly(mesh, count, static_cast<unsigned>(config.seed), &triangle);
    out.samples = samples.size();
    if (samples.empty()) return out;

    const EmbreeScene scene(mesh);
    const double cos_max = std::cos(config.ghost_angle * kPi / 180.0);
    const bool patch = config.ghost_patch > 0.0;
    // A ray's first hit in [ghost_min, ghost_max] is a second surface of the same orientation.
    const auto parallel = [&](const RayHit& h, const Eigen::Vector3d& n) {
        return h.hit() && h.normal.dot(n) >= cos_max;
    };

    std::vector<Eigen::Vector3d> origins, directions, normals;
    std::vector<RayHit> hits;
    for (std::size_t begin = 0; begin < samples.size(); begin += kChunk) {
        const std::size_t end = std::min(samples.size(), begin + kChunk);
        // Rays 2k and 2k + 1: sample begin + k along -n and +n.
        normals.resize(end - begin);
        origins.resize(2 * (end - begin));
        directions.resize(2 * (end - begin));
        for (std::size_t i = begin; i < end; ++i) {
            const Eigen::Vector3d n = triangleNormal(mesh, triangle[i]);
            const std::size_t k = i - begin;
            normals[k] = n;
            origins[2 * k] = origins[2 * k + 1] = samples[i];
            directions[2 * k] = -n;
            directions[2 * k + 1] = n;
        }
        scene.intersect(origins, directions, config.ghost_min, config.ghost_max, hits);
        // The candidates (sample, direction) whose centre ray found a parallel surface, then
        // the four rays of each candidate's patch.
        std::vector<std::size_t> candidates;
        for (std::size_t r = 0; r < hits.size(); ++r) {
            if (parallel(hits[r], normals[r / 2])) candidates.push_back(r);
        }
        std::vector<char> doubled(end - begin, 0);
        if (!patch) {
            for (const std::size_t r : candidates) doubled[r / 2] = 1;
        } else {
            std::vector<Eigen::Vector3d> patch_origins, patch_directions;
            patch_origins.reserve(4 * candidates.size());
            patch_directions.reserve(4 * candidates.size());
            for (const std::size_t r : candidates) {
                const Eigen::Vector3d& n = normals[r / 2];
                const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
                const std::array<Eigen::Vector3d, 4> offsets{t1, -t1, t2, -t2};
                for (const Eigen::Vector3d& o : offsets) {
                    patch_origins.push_back(origins[r] + config.ghost_patch * o);
                    patch_directions.push_back(directions[r]);
                }
            }
            std::vector<RayHit> patch_hits;
            scene.intersect(patch_origins, patch_directions, config.ghost_min, config.ghost_max,
                            patch_hits);
            for (std::size_t c = 0; c < candidates.size(); ++c) {
                const Eigen::Vector3d& n = normals[candidates[c] / 2];
                bool covered = true;
                for (std::size_t j = 0; j < 4; ++j) covered &= parallel(patch_hits[4 * c + j], n);
                if (covered) doubled[candidates[c] / 2] = 1;
            }
        }
        out.doubled_samples +=
            static_cast<std::size_t>(std::count(doubled.begin(), doubled.end(), 1));
    }
    out.percent =
        100.0 * static_cast<double>(out.doubled_samples) / static_cast<double>(out.samples);
    out.doubled_area = out.percent / 100.0 * out.mesh_area;
    return out;
}

}  // namespace lidarmesh
