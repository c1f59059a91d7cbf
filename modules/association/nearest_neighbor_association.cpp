#include "association/nearest_neighbor_association.hpp"

#include "association/parallel_collect.hpp"

namespace lidarmesh {

void NearestNeighborAssociation::setTarget(const RegistrationTarget& target) {
    if (mesh_ && target.mesh == mesh_ && target.version == version_) return;
    mesh_ = target.mesh;
    version_ = target.version;
    tree_.reset();
    if (!mesh_ || mesh_->vertices.empty()) return;
    if (mesh_->vertex_normals.size() == mesh_->vertices.size()) {
        normals_ = mesh_->vertex_normals;
    } else {
        TriangleMesh copy;
        copy.vertices = mesh_->vertices;
        copy.triangles = mesh_->triangles;
        copy.computeVertexNormals();
        normals_ = std::move(copy.vertex_normals);
    }
    tree_ = std::make_unique<KdTree3d>(mesh_->vertices);
}

void NearestNeighborAssociation::associate(const std::vector<Eigen::Vector3d>& points,
                                           const Eigen::Vector3d&, Correspondences& out) const {
    out.clear();
    if (!tree_) return;
    const double gate2 = config_.max_distance * config_.max_distance;
    parallelCollect(points.size(), out, [&](std::size_t i, Correspondences& local) {
        std::size_t j = 0;
        double d2 = 0.0;
        if (!tree_->nearest(points[i], j, d2) || d2 > gate2) return;
        local.add(static_cast<int>(i), mesh_->vertices[j], normals_[j]);
    });
}

}  // namespace lidarmesh
