#pragma once
// map: {type: last_scan} - only the previous scan: frame-to-frame ICP, the weakest baseline of
// PUMA's Table II. With voxel_size > 0 the scan is voxel-averaged first.

#include "core/scan_filters.hpp"
#include "maps/map.hpp"

namespace lidarmesh {

class LastScanMap : public Map {
public:
    struct Config : lidarmesh::Config<Config> {
        double voxel_size = 0.0;  // metres, 0 keeps every point
        template <class V>
        void fields(V& v) {
            v("voxel_size", voxel_size, "voxel of the kept scan [m], 0 = every point");
        }
        void validate(const ConfigNode& node) const {
            require(voxel_size >= 0.0, node, "voxel_size", ">= 0", voxel_size);
        }
    };
    explicit LastScanMap(const Config& config) : config_(config) {}

    std::vector<TargetKind> provides() const override { return {TargetKind::Points}; }
    void integrate(const Scan& input, const SE3& pose) override {
        const Scan scan = voxelDownsample(input, config_.voxel_size);
        auto cloud = std::make_shared<PointCloud>();
        cloud->points.reserve(scan.size());
        for (const auto& p : scan.points) cloud->points.push_back(pose * p);
        if (scan.hasNormals()) {
            cloud->normals.reserve(scan.size());
            for (const auto& n : scan.normals) cloud->normals.push_back(pose.rotation() * n);
        }
        cloud_ = std::move(cloud);
        ++version_;
    }
    RegistrationTarget target() const override { return RegistrationTarget::ofPoints(cloud_, version_); }
    std::size_t memoryBytes() const override {
        return (cloud_->points.size() + cloud_->normals.size()) * sizeof(Eigen::Vector3d);
    }

private:
    Config config_;
    std::shared_ptr<PointCloud> cloud_ = std::make_shared<PointCloud>();
    std::uint64_t version_ = 0;
};

}  // namespace lidarmesh
