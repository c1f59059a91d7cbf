// The normals stage on a simulated city scan (HDL-64E): each estimated normal is compared with
// the normal of the world triangle the point lies on, found by casting the point's own ray onto
// the world mesh. Edges, poles and thin objects make a tail of wrong normals for any estimator,
// so the tests bound the median and the 80th percentile. Without range noise the estimators
// must be nearly exact; with KITTI-like 2 cm noise the range image's cross product of adjacent
// pixels (a few cm apart) is far noisier than PCA over 20 neighbours (measured medians 10.6 and
// 4.2 deg), as expected.

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "normals/pca_normals.hpp"
#include "normals/range_image_normals.hpp"
#include "raycast/embree_scene.hpp"
#include "sim/simulator.hpp"

using namespace lidarmesh;

namespace {

sim::SimulationConfig cityConfig(double range_noise) {
    sim::SimulationConfig c;
    c.frames = 4;
    c.seed = 3;
    c.ground_truth.enabled = false;
    c.lidar.range_noise = range_noise;
    return c;
}

// Both simulators share the world and the trajectory; only the range noise differs.
const sim::Simulator& simulator(bool noisy) {
    static const sim::Simulator exact(cityConfig(0.0));
    static const sim::Simulator kitti_like(cityConfig(0.02));
    return noisy ? kitti_like : exact;
}

Scan cityScan(bool noisy) { return simulator(noisy).frame(2).scan; }

// Angles in degrees between each valid estimated normal and the true surface normal, and the
// number of points whose estimate faces away from the sensor.
struct NormalErrors {
    std::vector<double> degrees;
    std::size_t facing_away = 0;
    double quantile(double q) const {
        std::vector<double> d = degrees;
        const auto k = static_cast<std::size_t>(q * static_cast<double>(d.size() - 1));
        std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
        return d[k];
    }
};

NormalErrors compareWithWorld(const Scan& scan) {
    const sim::Simulator& sim = simulator(false);
    const SE3 pose = sim.sensorPose(sim.frameTime(2));
    std::vector<Eigen::Vector3d> directions;
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (scan.normals[i].isZero()) continue;
        directions.push_back(pose.rotation() * (scan.points[i] - scan.origin));
        index.push_back(i);
    }
    std::vector<RayHit> hits;
    sim.staticScene().intersect({pose * scan.origin}, directions, 0.0, 1.2, hits);
    NormalErrors e;
    for (std::size_t k = 0; k < index.size(); ++k) {
        if (!hits[k].hit()) continue;
        const Eigen::Vector3d n = pose.rotation() * scan.normals[index[k]];
        // The world's winding is arbitrary: compare unoriented, check orientation separately.
        const double c = std::min(1.0, std::abs(n.dot(hits[k].normal)));
        e.degrees.push_back(std::acos(c) * 180.0 / M_PI);
        if (n.dot(directions[k]) > 0.0) ++e.facing_away;
    }
    return e;
}

}  // namespace

TEST_CASE("range-image normals follow the world's surfaces and face the sensor",
          "[normals][range_image]") {
    Scan scan = cityScan(false);
    const std::size_t n = scan.size();
    RangeImageNormals{RangeImageNormals::Config{}}.compute(scan);
    REQUIRE(scan.size() == n);
    REQUIRE(scan.normals.size() == n);
    const NormalErrors e = compareWithWorld(scan);
    // Most points within the 50 m default range get a normal.
    CHECK(e.degrees.size() > n / 2);
    CHECK(e.quantile(0.5) < 0.1);
    CHECK(e.quantile(0.8) < 1.0);
    // Only grazing points that share a pixel with its nearest point may face away.
    CHECK(e.facing_away * 1000 < e.degrees.size());

    Scan noisy = cityScan(true);
    RangeImageNormals{RangeImageNormals::Config{}}.compute(noisy);
    const NormalErrors en = compareWithWorld(noisy);
    CHECK(en.degrees.size() > n / 2);
    CHECK(en.quantile(0.5) < 15.0);
    CHECK(en.quantile(0.8) < 35.0);
    // Beyond max_range there is no normal.
    for (std::size_t i = 0; i < n; ++i) {
        if ((scan.points[i] - scan.origin).norm() > 50.0) CHECK(scan.normals[i].isZero());
    }
}

TEST_CASE("PCA normals follow the world's surfaces and face the sensor", "[normals][pca]") {
    for (const bool noisy : {false, true}) {
        CAPTURE(noisy);
        Scan scan = cityScan(noisy);
        PcaNormals{PcaNormals::Config{}}.compute(scan);
        REQUIRE(scan.normals.size() == scan.size());
        const NormalErrors e = compareWithWorld(scan);
        CHECK(e.degrees.size() > scan.size() * 3 / 4);
        CHECK(e.quantile(0.5) < (noisy ? 6.0 : 0.1));
        CHECK(e.quantile(0.8) < (noisy ? 15.0 : 1.0));
        CHECK(e.facing_away * 1000 < e.degrees.size());
    }
}

TEST_CASE("range-image normals: the vertex map keeps the nearest point of each pixel",
          "[normals][range_image][vertex_map]") {
    const Scan input = cityScan(false);
    RangeImageNormals::Config c;
    c.vertex_map = "scan";
    Scan scan = input;
    RangeImageNormals{c}.compute(scan);

    REQUIRE(scan.isOrganised());
    CHECK(scan.width == c.width);
    CHECK(scan.height == c.height);
    REQUIRE(scan.normals.size() == scan.size());
    // One point per pixel, in row-major order, each a point of the input within max_range.
    CHECK(scan.size() <= static_cast<std::size_t>(c.width * c.height));
    CHECK(scan.size() > input.size() / 3);
    CHECK(std::is_sorted(scan.pixels.begin(), scan.pixels.end()));
    CHECK(std::set<int>(scan.pixels.begin(), scan.pixels.end()).size() == scan.size());
    for (const auto& p : scan.points) CHECK((p - scan.origin).norm() <= c.max_range);

    // The same normals as without the vertex map, for the points that won their pixel.
    Scan full = input;
    RangeImageNormals{RangeImageNormals::Config{}}.compute(full);
    std::map<std::array<double, 3>, std::size_t> index_of;
    for (std::size_t i = 0; i < full.size(); ++i) {
        index_of[{full.points[i].x(), full.points[i].y(), full.points[i].z()}] = i;
    }
    std::size_t same = 0;
    for (std::size_t k = 0; k < scan.size(); ++k) {
        const auto it = index_of.find({scan.points[k].x(), scan.points[k].y(), scan.points[k].z()});
        REQUIRE(it != index_of.end());
        if (full.normals[it->second] == scan.normals[k]) ++same;
    }
    CHECK(same == scan.size());
    const NormalErrors e = compareWithWorld(scan);
    CHECK(e.quantile(0.8) < 1.0);
    CHECK(e.facing_away == 0);
}

TEST_CASE("range-image normals reach the ground out to max_range", "[normals][range_image]") {
    // Two beams 0.42 deg apart meet the ground from 1.73 m about 0.2 x range apart at 50 m; the
    // default max_gap must take them for the same surface, or the mesher never sees that ground.
    const Scan input = cityScan(false);
    const sim::Simulator& sim = simulator(false);
    const SE3 pose = sim.sensorPose(sim.frameTime(2));
    auto groundWithNormal = [&](const RangeImageNormals::Config& c) {
        Scan scan = input;
        RangeImageNormals{c}.compute(scan);
        std::size_t ground = 0, with_normal = 0;
        for (std::size_t i = 0; i < scan.size(); ++i) {
            const double range = (scan.points[i] - scan.origin).norm();
            // Ground: well below the sensor, 35-48 m away (the road and pavements are flat).
            if (range < 35.0 || range > 48.0) continue;
            if ((pose * scan.points[i]).z() > (pose * scan.origin).z() - 1.5) continue;
            ++ground;
            if (!scan.normals[i].isZero()) ++with_normal;
        }
        REQUIRE(ground > 200);
        return static_cast<double>(with_normal) / static_cast<double>(ground);
    };
    RangeImageNormals::Config strict;
    strict.max_gap = 0.1;
    const double fraction = groundWithNormal(RangeImageNormals::Config{});
    const double strict_fraction = groundWithNormal(strict);
    CAPTURE(fraction, strict_fraction);
    CHECK(fraction > 0.8);
    CHECK(strict_fraction < 0.5);  // why the default is not 0.1
}

TEST_CASE("range-image normals: vertex_map registration keeps every point for the map",
          "[normals][range_image][vertex_map]") {
    const Scan input = cityScan(false);
    RangeImageNormals::Config c;
    c.vertex_map = "scan";
    Scan replaced = input;
    RangeImageNormals{c}.compute(replaced);
    Scan every = input;
    CHECK_FALSE(RangeImageNormals{RangeImageNormals::Config{}}.computeWithSource(every));
    Scan again = input;  // with vertex_map: scan the replaced scan itself registers
    CHECK_FALSE(RangeImageNormals{c}.computeWithSource(again));
    CHECK(again.points == replaced.points);

    c.vertex_map = "registration";
    Scan scan = input;
    const std::optional<Scan> source = RangeImageNormals{c}.computeWithSource(scan);
    // The map's scan is untouched but for its normals, the same as with vertex_map: none...
    REQUIRE(scan.size() == input.size());
    CHECK(scan.points == input.points);
    CHECK(scan.normals == every.normals);
    // ... and registration gets exactly the vertex map of vertex_map: scan.
    REQUIRE(source);
    CHECK(source->points == replaced.points);
    CHECK(source->normals == replaced.normals);
    CHECK(source->pixels == replaced.pixels);
}
