#include "association/mesh_sample_association.hpp"

#include <cmath>
#include <random>

#include "association/parallel_collect.hpp"

namespace lidarmesh {

void MeshSampleAssociation::setTarget(const RegistrationTarget& target) {
    if (mesh_ && target.mesh == mesh_ && target.version == version_) return;
    mesh_ = target.mesh;
    version_ = target.version;
    tree_.reset();
    samples_.clear();
    sample_normals_.clear();
    if (!mesh_) return;
    // Each triangle gets floor(area * density) samples plus one more with the remainder's
    // probability, so the expected count is exact; positions are uniform by the
    // square-root parameterisation (Osada et al. 2002, Eq. 1).
    std::mt19937_64 rng(static_cast<std::uint64_t>(config_.seed));
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    for (const auto& t : mesh_->triangles) {
        const Eigen::Vector3d& a = mesh_->vertices[t[0]];
        const Eigen::Vector3d& b = mesh_->vertices[t[1]];
        const Eigen::Vector3d& c = mesh_->vertices[t[2]];
        const Eigen::Vector3d cross = (b - a).cross(c - a);
        const double area = 0.5 * cross.norm();
        if (area <= 0.0) continue;
        const double expected = area * config_.samples_per_m2;
        int n = static_cast<int>(std::floor(expected));
        if (uniform(rng) < expected - n) ++n;
        const Eigen::Vector3d normal = cross.normalized();
        for (int k = 0; k < n; ++k) {
            const double r1 = std::sqrt(uniform(rng));
            const double r2 = uniform(rng);
            samples_.push_back((1.0 - r1) * a + r1 * (1.0 - r2) * b + r1 * r2 * c);
            sample_normals_.push_back(normal);
        }
    }
    if (!samples_.empty()) tree_ = std::make_unique<KdTree3d>(samples_);
}

void MeshSampleAssociation::associate(const std::vector<Eigen::Vector3d>& points,
                                      const Eigen::Vector3d&, Correspondences& out) const {
    out.clear();
    if (!tree_) return;
    const double gate2 = config_.max_distance * config_.max_distance;
    parallelCollect(points.size(), out, [&](std::size_t i, Correspondences& local) {
        std::size_t j = 0;
        double d2 = 0.0;
        if (!tree_->nearest(points[i], j, d2) || d2 > gate2) return;
        local.add(static_cast<int>(i), samples_[j], sample_normals_[j]);
    });
}

}  // namespace lidarmesh
