#include "maps/tsdf_map.hpp"

#include "maps/detail/tsdf_volume.hpp"

namespace lidarmesh {

void TsdfMap::Config::validate(const ConfigNode& node) const {
    require(voxel_size > 0.0, node, "voxel_size", "> 0", voxel_size);
    require(truncation >= 1.0, node, "truncation", ">= 1 voxel", truncation);
    require(min_weight >= 0.0, node, "min_weight", ">= 0", min_weight);
    require(prune_every >= 0, node, "prune_every", ">= 0", prune_every);
    require(remesh_every >= 1, node, "remesh_every", ">= 1", remesh_every);
    require(target_range >= 0.0, node, "target_range", ">= 0", target_range);
}

TsdfMap::TsdfMap(const Config& config) : config_(config) {
    maps_detail::TsdfParams p;
    p.voxel_size = config.voxel_size;
    p.truncation = config.truncation * config.voxel_size;
    p.linear_weighting = config.weighting == "linear";
    p.space_carving = config.space_carving;
    volume_ = std::make_unique<maps_detail::TsdfVolume>(p);
}

TsdfMap::~TsdfMap() = default;

void TsdfMap::integrate(const Scan& scan, const SE3& pose) {
    std::vector<Eigen::Vector3d> points;
    points.reserve(scan.size());
    for (const auto& p : scan.points) points.push_back(pose * p);
    const Eigen::Vector3d origin = pose * scan.origin;
    volume_->integrate(points, origin);
    ++scans_;
    if (config_.prune_every > 0 && scans_ % config_.prune_every == 0) {
        volume_->prune(config_.min_weight);
    }
    // After the first scan, so registration has a target at once, then every k scans.
    if ((scans_ - 1) % config_.remesh_every == 0) {
        std::optional<Eigen::AlignedBox3d> region;
        if (config_.target_range > 0.0) {
            const Eigen::Vector3d r = Eigen::Vector3d::Constant(config_.target_range);
            region = Eigen::AlignedBox3d(origin - r, origin + r);
        }
        target_ =
            std::make_shared<const TriangleMesh>(volume_->extractMesh(config_.min_weight, region));
        ++version_;
    }
}

std::size_t TsdfMap::memoryBytes() const { return volume_->gridBytes(); }

std::vector<std::pair<std::string, std::size_t>> TsdfMap::memoryParts() const {
    return {{"tsdf_grid", volume_->gridBytes()}};
}

std::optional<TriangleMesh> TsdfMap::mesh() const {
    return volume_->extractMesh(config_.min_weight);
}

std::optional<double> TsdfMap::signedDistance(const Eigen::Vector3d& p) const {
    return volume_->signedDistance(p, config_.min_weight);
}

std::size_t TsdfMap::activeVoxels() const { return volume_->activeVoxels(); }

}  // namespace lidarmesh
