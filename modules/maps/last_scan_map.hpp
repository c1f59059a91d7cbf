#pragma once
// map: {type: last_scan} - only the previous scan: frame-to-frame ICP, the weakest baseline of
// PUMA's Table II. With voxel_size > 0 the scan is voxel-averaged first.

#include "core/checkpoint_archive.hpp"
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
    // Keeps the scan and its pose; the world cloud is made when a target is first asked for,
    // since frame-to-map pipelines keep this map only for the lost-track fallback.
    void integrate(const Scan& input, const SE3& pose) override {
        scan_ = input;
        pose_ = pose;
        cloud_.reset();
        ++version_;
    }
    RegistrationTarget target() const override {
        return RegistrationTarget::ofPoints(worldCloud(), version_);
    }
    std::size_t memoryBytes() const override {
        const auto cloud = worldCloud();
        return (cloud->points.size() + cloud->normals.size()) * sizeof(Eigen::Vector3d);
    }

    // The scan and its pose; the world cloud is made again when asked.
    bool checkpointable() const override { return true; }
    void save(CheckpointWriter& out) const override {
        out.section("map.last_scan");
        out.u64(version_);
        out.se3(pose_);
        out.scan(scan_);
    }
    void load(CheckpointReader& in) override {
        in.section("map.last_scan");
        version_ = in.u64();
        pose_ = in.se3();
        scan_ = in.scan();
        cloud_.reset();
    }

private:
    std::shared_ptr<const PointCloud> worldCloud() const {
        if (cloud_) return cloud_;
        const Scan scan = voxelDownsample(scan_, config_.voxel_size);
        auto cloud = std::make_shared<PointCloud>();
        cloud->points.reserve(scan.size());
        for (const auto& p : scan.points) cloud->points.push_back(pose_ * p);
        if (scan.hasNormals()) {
            cloud->normals.reserve(scan.size());
            for (const auto& n : scan.normals) cloud->normals.push_back(pose_.rotation() * n);
        }
        cloud_ = std::move(cloud);
        return cloud_;
    }

    Config config_;
    Scan scan_;
    SE3 pose_;
    mutable std::shared_ptr<const PointCloud> cloud_;  // scan_ in the world frame, once asked
    std::uint64_t version_ = 0;
};

}  // namespace lidarmesh
