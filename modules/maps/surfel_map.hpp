#pragma once
// map: {type: surfel} - a surfel map in the manner of SuMa (Behley & Stachniss, "Efficient
// Surfel-Based SLAM using 3D Laser Range Data in Urban Environments", RSS 2018, Sec. III-D):
// the surfel baseline of PUMA's Table I and Fig. 4.
//
// Each surfel has a position, a normal, a radius, a stability log-odds and its creation and
// last update scan. A measurement (a scan point with its normal) of radius
// r = sqrt(2) d p / clamp(cos(incidence), 0.5, 1) (d range, p pixel_size) is fused into the
// surfel whose disc covers it nearest to the disc's centre (distance in the disc's plane),
// within max_distance of its plane and max_angle of its normal; otherwise it starts a new
// surfel. A fused surfel gains stability
// odds(p_stable exp(-a^2/sigma_angle^2) exp(-d^2/sigma_distance^2)) - odds(p_prior) (a = |n_s x
// n|, d = plane distance); the nearest covering surfel that disagrees loses odds(p_prior) -
// odds(p_unstable) when nothing agrees with the measurement or when the ray passes through it.
// Surfels whose log-odds fall below odds(p_unstable), and unstable ones (log-odds < 0) not
// updated for unstable_age scans, are removed.
//
// Two departures from SuMa, which runs on a GPU: association searches a voxel hash of the
// surfels (`cell_size`; the 8 cells nearest the point, so a disc reaches at least half a cell)
// instead of rendering the surfels into the current range image, so a ray penalises only the
// surfels near its end point, not every one it passes; and every compatible measurement is
// averaged in, with weight (r_surfel / r_measurement)^2 capped at 1 (SuMa integrates only
// smaller-radius measurements, so a static sensor would never refine a surfel), the
// accumulated weight capped at max_weight.
//
// Registration target: Points - the surfel centres with their normals (association:
// point_map). cloud() is the same (written to map.ply); writePly() adds radius and stability;
// discsMesh() meshes every surfel as a disc for viewing, and mesh() returns it when
// export_discs is true. Memory: the surfels as stored (count x sizeof(Surfel)).

#include <unordered_map>

#include "core/voxel_hash.hpp"
#include "maps/map.hpp"

namespace lidarmesh {

struct Surfel {
    Eigen::Vector3d position;  // world frame
    Eigen::Vector3d normal;    // unit, towards the sensors that saw it
    float radius = 0.0F;       // metres
    float log_odds = 0.0F;     // stability
    float weight = 0.0F;       // accumulated measurement weight
    int created = 0;           // scan index
    int updated = 0;           // last scan it was fused with a measurement
    int checked = -1;          // last scan its stability changed (at most once a scan)
};

class SurfelMap : public Map {
public:
    struct Config : lidarmesh::Config<Config> {
        double cell_size = 0.2;
        double pixel_size = 0.4;  // deg
        double min_radius = 0.05;
        double max_radius = 1.0;
        double max_distance = 0.2;
        double max_angle = 45.0;  // deg
        double p_stable = 0.6;
        double p_unstable = 0.4;
        double p_prior = 0.5;
        double sigma_angle = 1.0;
        double sigma_distance = 1.0;
        int unstable_age = 3;
        double max_weight = 20.0;
        bool export_discs = false;
        template <class V>
        void fields(V& v) {
            v("cell_size", cell_size, "voxel hash cell for the association search [m]");
            v("pixel_size", pixel_size, "angular size of a measurement [deg]");
            v("min_radius", min_radius, "smallest surfel radius [m]");
            v("max_radius", max_radius, "measurements of a larger radius are skipped [m]");
            v("max_distance", max_distance, "largest point-to-plane distance to fuse [m]");
            v("max_angle", max_angle, "largest normal angle to fuse [deg]");
            v("p_stable", p_stable, "stability evidence of a perfect match");
            v("p_unstable", p_unstable, "stability evidence of a disagreeing measurement");
            v("p_prior", p_prior, "prior stability");
            v("sigma_angle", sigma_angle, "match quality: scale of |n_s x n|");
            v("sigma_distance", sigma_distance, "match quality: scale of the plane distance [m]");
            v("unstable_age", unstable_age,
              "unstable surfels not updated for this many scans are removed");
            v("max_weight", max_weight, "cap of a surfel's accumulated weight");
            v("export_discs", export_discs, "mesh() returns the surfels as discs (mesh.ply)");
        }
        void validate(const ConfigNode& node) const;
    };
    explicit SurfelMap(const Config& config) : config_(config) {}

    std::vector<TargetKind> provides() const override { return {TargetKind::Points}; }
    // Needs scan normals (a normals stage); DataError otherwise.
    void integrate(const Scan& scan, const SE3& pose) override;
    RegistrationTarget target() const override { return RegistrationTarget::ofPoints(cloud_, version_); }
    std::size_t memoryBytes() const override { return count_ * sizeof(Surfel); }
    std::optional<TriangleMesh> mesh() const override;
    std::optional<PointCloud> cloud() const override { return *cloud_; }

    std::size_t size() const { return count_; }
    std::vector<Surfel> surfels() const;
    // Every surfel as a disc of `segments` triangles around its centre, facing its normal.
    TriangleMesh discsMesh(int segments = 8) const;
    // Binary PLY: x y z nx ny nz radius log_odds created updated, one vertex per surfel.
    void writePly(const std::string& path) const;

private:
    struct Cell {
        std::vector<Surfel> surfels;
    };
    void removeUnstable(int now);
    void rebuildCloud();

    Config config_;
    std::unordered_map<Voxel, Cell, VoxelHash> cells_;  // by the voxel of the creation point
    std::size_t count_ = 0;
    int scans_ = 0;
    std::shared_ptr<PointCloud> cloud_ = std::make_shared<PointCloud>();
    std::uint64_t version_ = 0;
};

}  // namespace lidarmesh
