#pragma once
// map: {type: last_scan} - only the previous scan: frame-to-frame ICP, the weakest baseline of
// PUMA's Table II.

#include "maps/map.hpp"

namespace lidarmesh {

class LastScanMap : public Map {
public:
    struct Config : lidarmesh::Config<Config> {
        template <class V>
        void fields(V&) {}
    };
    explicit LastScanMap(const Config&) {}

    std::vector<TargetKind> provides() const override { return {TargetKind::Points}; }
    void integrate(const Scan& scan, const SE3& pose) override {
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
    RegistrationTarget target() const override { return {nullptr, cloud_, version_}; }
    std::size_t memoryBytes() const override {
        return (cloud_->points.size() + cloud_->normals.size()) * sizeof(Eigen::Vector3d);
    }

private:
    std::shared_ptr<PointCloud> cloud_ = std::make_shared<PointCloud>();
    std::uint64_t version_ = 0;
};

}  // namespace lidarmesh
