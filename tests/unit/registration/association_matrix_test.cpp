// The registration matrix, in the manner of small_gicp's tests: every valid association x
// metric x kernel aligns a simulated city scan (HDL-64E, 2 cm noise, 0.75 m voxels) from two
// perturbed starts and must land within a stated pose error of the truth. The mesh
// associations register against the world's surface around the sensor (finely subdivided, as
// dense as a Poisson mesh); point_map against the previous scan (frame-to-frame ICP), and
// voxel_hash against the same scan kept as map: points keeps it (0.5 m voxels, 20 a voxel).
//   point_to_plane, plane_to_plane: from 0.5 m and 5 deg off, within 2 cm and 0.1 deg of the
//     truth against the mesh; against the previous scan alone (point_map, frame-to-frame)
//     within 3 cm (measured 0.8-2.1 cm: one sparse scan is a poorer target than a surface);
//   point_to_point: from 0.1 m and 1 deg off, within 20 cm and 0.5 deg (measured worst:
//     16 cm, 0.36 deg): it crawls along the street (each pair pulls only towards a sample up
//     to half the sampling away), still moving after 30 iterations; from 0.5 m it stalls.
// Ray casting with point-to-point is refused when the pipeline is built (its pairs lie on the
// point's own ray, so only range is measured: from 0.1 m, 1 deg it drifted 1.8 m), as are
// combinations whose stages do not fit.

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>

#include "association/association.hpp"
#include "core/error.hpp"
#include "core/scan_filters.hpp"
#include "normals/range_image_normals.hpp"
#include "pipelines/odometry/odometry_pipeline.hpp"
#include "registration/gauss_newton.hpp"
#include "registration/kernel.hpp"
#include "registration/metric.hpp"
#include "sim/local_surface.hpp"
#include "sim/simulator.hpp"

using namespace lidarmesh;

namespace {

struct ScanPair {
    Scan source;  // sensor frame, with normals, voxel-downsampled
    SE3 truth;    // its pose
    RegistrationTarget mesh;
    RegistrationTarget previous;  // the scan before, in the world frame, with normals
    RegistrationTarget voxels;    // the same scan in a voxel hash
};

const ScanPair& cityPair() {
    static const ScanPair pair = [] {
        sim::SimulationConfig c;
        c.frames = 12;
        c.seed = 7;
        c.ground_truth.enabled = false;
        const sim::Simulator sim(c);
        const RangeImageNormals normals{RangeImageNormals::Config{}};
        ScanPair p;
        Scan source = sim.frame(10).scan;
        normals.compute(source);
        p.source = voxelDownsample(source, 0.75);
        p.truth = sim.sensorPose(sim.frameTime(10));

        Scan before = sim.frame(9).scan;
        normals.compute(before);
        before = voxelDownsample(before, 0.25);
        const SE3 pose = sim.sensorPose(sim.frameTime(9));
        auto cloud = std::make_shared<PointCloud>();
        for (std::size_t i = 0; i < before.size(); ++i) {
            cloud->points.push_back(pose * before.points[i]);
            cloud->normals.push_back(pose.rotation() * before.normals[i]);
        }
        p.previous = RegistrationTarget::ofPoints(cloud, 1);
        auto voxels = std::make_shared<VoxelHashMap>(0.5, 20);
        voxels->insert(cloud->points, cloud->normals);
        p.voxels = RegistrationTarget::ofVoxels(voxels, 1);
        p.mesh = RegistrationTarget::ofMesh(
            std::make_shared<TriangleMesh>(sim::localSurface(
                sim.world().static_mesh, p.truth.translation(), 50.0, 0.25)),
            1);
        return p;
    }();
    return pair;
}

Vector6d start(double tx, double ty, double tz, double rx, double ry, double rz) {
    Vector6d xi;
    xi << tx, ty, tz, rx * M_PI / 180, ry * M_PI / 180, rz * M_PI / 180;
    return xi;
}

}  // namespace

TEST_CASE("Registration matrix: association x metric x kernel from perturbed starts",
          "[registration][matrix]") {
    const ScanPair& pair = cityPair();
    REQUIRE(pair.source.size() > 2000);
    // Offsets in the sensor frame: 0.5 m and 5 deg, and an oblique one of about 0.45 m, 4 deg.
    const std::vector<Vector6d> starts{start(0.5, 0, 0, 0, 0, 5), start(-0.3, 0.3, 0.1, 2, -2, -3)};
    for (const auto& assoc_name : associationRegistry().names()) {
        const auto association =
            associationRegistry().create(ConfigNode::parse("type: " + assoc_name));
        const bool along_rays = association->pairsAlongRays();
        const TargetKind kind = association->accepts().front();
        const bool mesh = kind == TargetKind::Mesh;
        association->setTarget(mesh ? pair.mesh
                                    : (kind == TargetKind::Voxels ? pair.voxels : pair.previous));
        for (const auto& metric_name : metricRegistry().names()) {
            const auto metric = metricRegistry().create(ConfigNode::parse("type: " + metric_name));
            if (along_rays && !metric->needsTargetNormals()) continue;  // refused, see below
            for (const auto& kernel_name : kernelRegistry().names()) {
                const auto kernel =
                    kernelRegistry().create(ConfigNode::parse("type: " + kernel_name));
                const bool planar = metric->needsTargetNormals();
                const double tol_t = planar ? (mesh ? 0.02 : 0.03) : 0.20;
                const double tol_r = planar ? 0.1 : 0.5;
                for (std::size_t s = 0; s < starts.size(); ++s) {
                    INFO(assoc_name << " x " << metric_name << " x " << kernel_name << ", start "
                                    << s);
                    const RegistrationResult r = registerScan(
                        pair.source.points, pair.source.normals, pair.source.origin,
                        pair.truth * SE3::exp((planar ? 1.0 : 0.2) * starts[s]),
                        {*association, *metric, *kernel}, SolverConfig{});
                    const SE3 err = pair.truth.inverse() * r.pose;
                    INFO(err.translation().norm() << " m, " << err.angle() * 180 / M_PI
                                                  << " deg after " << r.iterations
                                                  << " iterations, " << r.correspondences
                                                  << " pairs");
                    CHECK(err.translation().norm() < tol_t);
                    CHECK(err.angle() * 180.0 / M_PI < tol_r);
                }
            }
        }
    }
}

namespace {
bool builds(const std::string& yaml) {
    try {
        OdometryPipeline pipeline(PipelineConfig::fromYaml(ConfigNode::parse(yaml, "matrix.yaml")));
        return true;
    } catch (const ConfigError&) {
        return false;
    }
}
std::string pipelineYaml(const std::string& normals, const std::string& association,
                         const std::string& metric, const std::string& map) {
    return "normals: {type: " + normals + "}\nregistration:\n  association: {type: " +
           association + "}\n  metric: {type: " + metric + "}\nmap: {type: " + map + "}\n";
}
}  // namespace

TEST_CASE("Registration matrix: combinations that do not fit are refused at build time",
          "[registration][matrix]") {
    for (const std::string metric : {"point_to_point", "point_to_plane", "plane_to_plane"}) {
        INFO(metric);
        const bool p2p = metric == "point_to_point";
        // Mesh associations need a mesh map, point_map a point map.
        for (const std::string mesh_assoc : {"nearest_neighbor", "mesh_sample"}) {
            CHECK(builds(pipelineYaml("range_image", mesh_assoc, metric, "mesh")));
            CHECK_FALSE(builds(pipelineYaml("range_image", mesh_assoc, metric, "points")));
        }
        CHECK(builds(pipelineYaml("range_image", "ray_cast", metric, "mesh")) == !p2p);
        CHECK_FALSE(builds(pipelineYaml("range_image", "ray_cast", metric, "points")));
        CHECK(builds(pipelineYaml("range_image", "point_map", metric, "points")));
        CHECK_FALSE(builds(pipelineYaml("range_image", "point_map", metric, "mesh")));
        CHECK(builds(pipelineYaml("range_image", "voxel_hash", metric, "points")));
        CHECK_FALSE(builds(pipelineYaml("range_image", "voxel_hash", metric, "last_scan")));
        CHECK_FALSE(builds(pipelineYaml("range_image", "voxel_hash", metric, "mesh")));
        // Without scan normals only point-to-point works (the planar metrics need source or
        // point-map normals, also for the frame-to-frame bootstrap).
        CHECK(builds(pipelineYaml("none", "point_map", metric, "points")) == p2p);
        CHECK(builds(pipelineYaml("none", "nearest_neighbor", metric, "mesh")) == p2p);
        CHECK(builds(pipelineYaml("pca", "ray_cast", metric, "mesh")) == !p2p);
    }
}
