// The solver's limit-cycle stop (registration/gauss_newton.cpp): near the optimum a ray-cast
// association can flip a few pairs between neighbouring triangles at each step, so that the
// estimate alternates between poses farther apart than the convergence bound, until the cap
// (PUMA on the real street clip: 12 of 21 frames at its 30 iterations, lidarmesh run
// --icp-trace). Here an association whose x-facing targets sit 0.1 mm farther out whenever the
// estimate is nearer the start than the far pose makes the same cycle by construction: each
// step is 0.1 mm, ten times the bound, and the estimate alternates between two poses.

#include <catch2/catch.hpp>

#include <random>

#include "association/association.hpp"
#include "registration/gauss_newton.hpp"
#include "registration/kernel.hpp"
#include "registration/metric.hpp"
#include "unit/registration/room_scan.hpp"

using namespace lidarmesh;

namespace {

constexpr double kFlip = 1e-4;  // m between the two target sets

// Each point's target is its own surface of the room, met along the surface normal; the
// x-facing surfaces (a wall, a side of the box) are kFlip farther along x while the estimate's
// x-translation is below kFlip / 2, as a ray that leaves one triangle for its neighbour.
class FlippingAssociation final : public Association {
public:
    explicit FlippingAssociation(const PointCloud& scan) : scan_(scan) {}
    std::vector<TargetKind> accepts() const override { return {TargetKind::Points}; }
    bool providesNormals() const override { return true; }
    void setMaxDistance(double) override {}
    double maxDistance() const override { return 1.0; }
    void setTarget(const RegistrationTarget&) override {}
    void associate(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d&,
                   Correspondences& out) const override {
        out.clear();
        double tx = 0.0;
        for (std::size_t i = 0; i < points.size(); ++i) tx += points[i].x() - scan_.points[i].x();
        tx /= static_cast<double>(points.size());
        const double shift = tx < 0.5 * kFlip ? kFlip : 0.0;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Eigen::Vector3d& n = scan_.normals[i];
            Eigen::Vector3d q = points[i] - n * n.dot(points[i] - scan_.points[i]);
            if (std::abs(n.x()) > 0.5) q.x() += shift;
            out.source.push_back(static_cast<int>(i));
            out.target.push_back(q);
            out.normal.push_back(n);
        }
    }

private:
    const PointCloud& scan_;
};

}  // namespace

TEST_CASE("the solver stops on a limit cycle of the association", "[registration][solver]") {
    std::mt19937 rng(3);
    const PointCloud scan = test::roomScan(rng, 500);
    const FlippingAssociation association(scan);
    const auto metric = metricRegistry().create(ConfigNode::parse("type: point_to_plane"));
    const auto kernel = kernelRegistry().create(ConfigNode::parse("{type: huber, scale: 0.5}"));
    SolverConfig config;  // PUMA's: 30 iterations, 1e-5
    const RegistrationResult r =
        registerScan(scan.points, scan.normals, Eigen::Vector3d::Zero(), SE3::identity(),
                     {association, *metric, *kernel}, config);
    INFO(r.iterations << " iterations, " << r.pose.translation().transpose() << " m");
    // 0 -> 0.1 mm -> 0: back within the bound of the pose two steps before.
    CHECK(r.converged);
    CHECK(r.iterations <= 4);
    CHECK(r.pose.translation().norm() <= 1.5 * kFlip);
    CHECK(r.pose.rotation().isApprox(Eigen::Matrix3d::Identity(), 1e-6));
}
