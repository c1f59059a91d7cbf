#include "meshing/ppm_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "raycast/embree_scene.hpp"

namespace lidarmesh {

void PpmMesh::Config::validate(const ConfigNode& node) const {
    require(continuity > 0.0, node, "continuity", "> 0", continuity);
    require(match_gate > 0.0 && match_gate < 1.0, node, "match_gate", "in (0, 1)", match_gate);
    require(angular_resolution >= 0.0, node, "angular_resolution", ">= 0", angular_resolution);
    require(max_observations == 0.0 || max_observations >= 1.0, node, "max_observations",
            "0 or >= 1", max_observations);
    require(local_radius >= 0.0, node, "local_radius", ">= 0", local_radius);
    require(width >= 2, node, "width", ">= 2", width);
    require(height >= 2, node, "height", ">= 2", height);
    require(fov_up > fov_down, node, "fov_up", "> fov_down", fov_up);
}

namespace {

enum class Pixel : unsigned char { Empty, New, Observed, Occluded };

constexpr double kDeg = M_PI / 180.0;

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    // atan2 of |a x b| and a . b: accurate for the tiny angles between neighbouring rays.
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

// The median angle between the rays of horizontally (else vertically) adjacent pixels.
double pixelPitch(const RangeImage& image, const std::vector<Eigen::Vector3d>& rays,
                  const std::vector<Pixel>& state) {
    std::vector<double> angles;
    for (int pass = 0; pass < 2 && angles.empty(); ++pass) {
        for (int v = 0; v + pass < image.height; ++v) {
            for (int u = 0; u + 1 - pass < image.width; ++u) {
                const int a = v * image.width + u;
                const int b = pass == 0 ? a + 1 : a + image.width;
                if (state[a] == Pixel::Empty || state[b] == Pixel::Empty) continue;
                angles.push_back(angleBetween(rays[a], rays[b]));
            }
        }
    }
    if (angles.empty()) return 0.25 * kDeg;
    const auto mid = angles.begin() + static_cast<std::ptrdiff_t>(angles.size() / 2);
    std::nth_element(angles.begin(), mid, angles.end());
    return *mid;
}

}  // namespace

TriangleMesh PpmMesh::localMesh(const Eigen::Vector3d& centre, std::vector<int>* ids) const {
    if (config_.local_radius <= 0.0) {
        if (ids) {
            ids->resize(mesh_.triangles.size());
            std::iota(ids->begin(), ids->end(), 0);
        }
        return mesh_;
    }
    const double r2 = config_.local_radius * config_.local_radius;
    std::vector<int> remap(mesh_.vertices.size(), -1);
    TriangleMesh out;
    const auto& gamma = mesh_.vertex_attributes.at("observations");
    auto& out_gamma = out.vertex_attributes["observations"];
    if (ids) ids->clear();
    for (std::size_t i = 0; i < mesh_.triangles.size(); ++i) {
        const auto& t = mesh_.triangles[i];
        bool near = false;
        for (int k = 0; k < 3 && !near; ++k)
            near = (mesh_.vertices[t[k]] - centre).squaredNorm() <= r2;
        if (!near) continue;
        Eigen::Vector3i r;
        for (int k = 0; k < 3; ++k) {
            if (remap[t[k]] < 0) {
                remap[t[k]] = static_cast<int>(out.vertices.size());
                out.vertices.push_back(mesh_.vertices[t[k]]);
                out_gamma.push_back(gamma[t[k]]);
            }
            r[k] = remap[t[k]];
        }
        out.triangles.push_back(r);
        out.triangle_normals.push_back(mesh_.triangle_normals[i]);
        if (ids) ids->push_back(static_cast<int>(i));
    }
    return out;
}

void PpmMesh::integrate(const Scan& scan, const SE3& pose) {
    stats_ = FrameStats{};
    const RangeImage image =
        RangeImage::of(scan, {config_.width, config_.height, config_.fov_up, config_.fov_down});
    const Eigen::Vector3d origin = pose * scan.origin;
    const std::size_t n = image.points.size();
    std::vector<Eigen::Vector3d> point(n, Eigen::Vector3d::Zero()), ray(n, Eigen::Vector3d::Zero());
    std::vector<double> range(n, 0.0);
    std::vector<Pixel> state(n, Pixel::Empty);
    std::vector<int> pixels;  // the valid ones
    for (std::size_t p = 0; p < n; ++p) {
        if (image.points[p] < 0) continue;
        point[p] = pose * scan.points[image.points[p]];
        range[p] = (point[p] - origin).norm();
        if (!(range[p] > 0.0) || !point[p].allFinite()) continue;
        ray[p] = (point[p] - origin) / range[p];
        state[p] = Pixel::New;
        pixels.push_back(static_cast<int>(p));
    }
    stats_.pixels = pixels.size();
    const double rho = config_.angular_resolution > 0.0 ? config_.angular_resolution * kDeg
                                                        : pixelPitch(image, ray, state);
    stats_.rho_deg = rho / kDeg;

    // 1. Cast every pixel's ray onto the mesh as it was before this frame.
    std::vector<int> hit_triangle(n, -1);
    if (!mesh_.empty() && !pixels.empty()) {
        std::vector<int> ids;
        std::unique_ptr<EmbreeScene> scene;
        if (config_.local_radius > 0.0) {
            scene = std::make_unique<EmbreeScene>(localMesh(origin, &ids));
        } else {
            scene = std::make_unique<EmbreeScene>(mesh_);
        }
        std::vector<Eigen::Vector3d> directions(pixels.size());
        for (std::size_t k = 0; k < pixels.size(); ++k) directions[k] = point[pixels[k]] - origin;
        std::vector<RayHit> hits;
        // t = 1 is the measurement; hits beyond the gate do not explain the pixel.
        scene->intersect({origin}, directions, 0.0, 1.0 + config_.match_gate, hits);
        for (std::size_t k = 0; k < pixels.size(); ++k) {
            if (!hits[k].hit()) continue;
            const int p = pixels[k];
            if (hits[k].t >= 1.0 - config_.match_gate) {
                state[p] = Pixel::Observed;
                hit_triangle[p] = ids.empty() ? hits[k].triangle : ids[hits[k].triangle];
                ++stats_.observed;
            } else {
                state[p] = Pixel::Occluded;
                ++stats_.occluded;
            }
        }
    }

    // 2. Maximum-likelihood update of the hit faces' vertices, pixel by pixel.
    auto& gamma = mesh_.vertex_attributes["observations"];
    for (const int p : pixels) {
        if (state[p] != Pixel::Observed) continue;
        const Eigen::Vector3d os = point[p] - origin;
        for (int k = 0; k < 3; ++k) {
            const int vi = mesh_.triangles[hit_triangle[p]][k];
            Eigen::Vector3d& v = mesh_.vertices[vi];
            const Eigen::Vector3d ov = v - origin;
            const double ov_norm = ov.norm();
            if (!(ov_norm > 0.0)) continue;
            const double g = 1.0 - std::min(angleBetween(ov, os) / rho, 1.0);  // angular gain
            if (g <= 0.0) continue;
            const Eigen::Vector3d innovation = (range[p] - ov_norm) * ov / ov_norm;
            double count = gamma[vi] + g;
            if (config_.max_observations > 0.0) count = std::min(count, config_.max_observations);
            v += (g / count) * innovation;
            gamma[vi] = count;
            ++stats_.updates;
        }
    }

    // 3. Triangulate the pixels whose rays missed the mesh.
    std::vector<int> vertex_of(n, -1);
    auto vertex = [&](int p) {
        if (vertex_of[p] < 0) {
            vertex_of[p] = static_cast<int>(mesh_.vertices.size());
            mesh_.vertices.push_back(point[p]);
            gamma.push_back(1.0);
        }
        return vertex_of[p];
    };
    auto continuous = [&](int a, int b) {
        const double lo = std::min(range[a], range[b]), hi = std::max(range[a], range[b]);
        return hi - lo <= config_.continuity * lo;
    };
    auto triangle = [&](int a, int b, int c) {
        if (state[a] != Pixel::New || state[b] != Pixel::New || state[c] != Pixel::New) return;
        if (!continuous(a, b) || !continuous(b, c) || !continuous(c, a)) return;
        const Eigen::Vector3d normal = (point[b] - point[a]).cross(point[c] - point[a]);
        if (normal.squaredNorm() == 0.0) return;
        if (normal.dot(origin - point[a]) < 0.0) std::swap(b, c);  // face the sensor
        mesh_.triangles.emplace_back(vertex(a), vertex(b), vertex(c));
        ++stats_.new_triangles;
    };
    const int w = image.width, columns = image.wraps ? w : w - 1;
    for (int y = 0; y + 1 < image.height; ++y) {
        for (int x = 0; x < columns; ++x) {
            const int x1 = (x + 1) % w;
            const int a = y * w + x, b = (y + 1) * w + x, c = y * w + x1, d = (y + 1) * w + x1;
            triangle(a, b, c);
            triangle(c, b, d);
        }
    }
    // Vertices moved: every normal is recomputed.
    mesh_.computeTriangleNormals();
}

}  // namespace lidarmesh
