#include "maps/ppm_map.hpp"

#include <numeric>

#include "maps/detail/mesh_memory.hpp"

namespace lidarmesh {

void PpmMap::integrate(const Scan& scan, const SE3& pose) {
    ppm_.integrate(scan, pose);
    const Eigen::Vector3d origin = pose * scan.origin;
    // A new object each time: the association may still hold the previous one.
    target_ = std::make_shared<const TriangleMesh>(ppm_.localMesh(origin, nullptr));
    ++version_;

    // The PPM paper's measure (Fig. 3): the plane fit of the mesh's vertices, and of the raw
    // per-frame triangulation of the same frame.
    PpmMesh raw(config_);
    raw.integrate(scan, pose);
    fit_ = fitPlane(ppm_.mesh().vertices, origin);
    raw_fit_ = fitPlane(raw.mesh().vertices, origin);
}

std::size_t PpmMap::memoryBytes() const {
    return ppm_.mesh().memoryBytes() + (target_ ? target_->memoryBytes() : 0);
}

std::vector<std::pair<std::string, std::size_t>> PpmMap::memoryParts() const {
    const auto mesh = maps_detail::MeshMemory::of(ppm_.mesh());
    return {{"mesh", mesh.geometry},
            {"mesh_attributes", mesh.attributes},
            {"target", target_ ? target_->memoryBytes() : 0}};
}

std::vector<std::pair<std::string, double>> PpmMap::statistics() const {
    const TriangleMesh& mesh = ppm_.mesh();
    const auto& gamma = mesh.vertex_attributes.at("observations");
    const double mean_gamma = gamma.empty() ? 0.0
                                            : std::accumulate(gamma.begin(), gamma.end(), 0.0) /
                                                  static_cast<double>(gamma.size());
    const auto& f = ppm_.lastFrame();
    return {{"vertices", static_cast<double>(mesh.vertices.size())},
            {"triangles", static_cast<double>(mesh.triangles.size())},
            {"pixels", static_cast<double>(f.pixels)},
            {"observed", static_cast<double>(f.observed)},
            {"occluded", static_cast<double>(f.occluded)},
            {"new_triangles", static_cast<double>(f.new_triangles)},
            {"vertex_updates", static_cast<double>(f.updates)},
            {"mean_observations", mean_gamma},
            {"plane_rms_m", fit_.rms},
            {"plane_correlation", fit_.correlation},
            {"raw_plane_rms_m", raw_fit_.rms},
            {"raw_plane_correlation", raw_fit_.correlation}};
}

}  // namespace lidarmesh
