#pragma once
// map: {type: ppm} - the probabilistic polygonal mesh of Cahier et al. 2011 (meshing/ppm_mesh.hpp)
// as a map: each registered frame refines the mesh in place (its vertices are running
// maximum-likelihood estimates) and extends it where rays miss it. The mesh is the
// registration target, so the odometry ray-casts onto the PPM - a pairing neither paper tried.
// PPM is incremental, which is why it is a map and not a `mesher` (meshers rebuild a surface
// from a point window). Settings: see PpmMesh::Config.
//
//   map: {type: ppm, continuity: 0.025, match_gate: 0.05, local_radius: 0}

#include <memory>

#include "maps/map.hpp"
#include "meshing/plane_fit.hpp"
#include "meshing/ppm_mesh.hpp"

namespace lidarmesh {

class PpmMap : public Map {
public:
    using Config = PpmMesh::Config;
    explicit PpmMap(const Config& config) : config_(config), ppm_(config) {}

    std::vector<TargetKind> provides() const override { return {TargetKind::Mesh}; }
    void integrate(const Scan& scan, const SE3& pose) override;
    RegistrationTarget target() const override { return RegistrationTarget::ofMesh(target_, version_); }
    // The mesh and the published target (a copy, or the part within local_radius).
    std::size_t memoryBytes() const override;
    // mesh (vertices x 3 x float64 + triangles x 3 x int32, as PUMA counts a mesh),
    // mesh_attributes (normals, observation counts), target.
    std::vector<std::pair<std::string, std::size_t>> memoryParts() const override;
    // Mesh size, what the last frame did (PpmMesh::FrameStats), the mean observation count,
    // and the PPM paper's flatness measure (meshing/plane_fit.hpp) of the mesh's vertices
    // (plane_*) and of the raw per-frame triangulation of the same frame (raw_plane_*), seen
    // from the frame's sensor origin: on the wall world, the curve of the paper's Fig. 3.
    std::vector<std::pair<std::string, double>> statistics() const override;
    // With per-vertex "observations" (the effective observation count Gamma).
    std::optional<TriangleMesh> mesh() const override { return ppm_.mesh(); }

    const PpmMesh& ppm() const { return ppm_; }

private:
    Config config_;
    PpmMesh ppm_;
    PlaneFit fit_, raw_fit_;
    std::shared_ptr<const TriangleMesh> target_;
    std::uint64_t version_ = 0;
};

}  // namespace lidarmesh
