#include "sim/rural_world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "sim/mesh_builder.hpp"
#include "sim/props.hpp"
#include "sim/random.hpp"
#include "sim/units.hpp"

namespace lidarmesh::sim {

void RuralConfig::validate(const ConfigNode& node) const {
    require(length >= 200.0 && length <= 50000.0, node, "length", "in [200, 50000]", length);
    require(road_width >= 4.0 && road_width <= 20.0, node, "road_width", "in [4, 20]", road_width);
    require(min_curve_radius >= 2.0 * corridor_half_width, node, "min_curve_radius",
            ">= 2 corridor_half_width (the terrain corridor must not fold over)", min_curve_radius);
    require(max_grade >= 0.0 && max_grade <= 0.12, node, "max_grade", "in [0, 0.12]", max_grade);
    require(terrain_relief >= 0.0 && terrain_relief <= 30.0, node, "terrain_relief", "in [0, 30]",
            terrain_relief);
    require(corridor_half_width >= road_width + 20.0, node, "corridor_half_width",
            ">= road_width + 20", corridor_half_width);
    require(trees >= 0.0 && trees <= 200.0, node, "trees", "in [0, 200]", trees);
    require(bushes >= 0.0 && bushes <= 200.0, node, "bushes", "in [0, 200]", bushes);
    require(house_spacing == 0.0 || house_spacing >= 50.0, node, "house_spacing", "0 or >= 50",
            house_spacing);
    require(pole_spacing == 0.0 || pole_spacing >= 10.0, node, "pole_spacing", "0 or >= 10",
            pole_spacing);
}

namespace {

// A sum of sinusoids with random phases: smooth, bounded, and its derivative bounded too.
struct Waves {
    struct Wave {
        double amplitude, wavenumber, phase;
        Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
    };
    std::vector<Wave> waves;

    double at(double s) const {
        double v = 0.0;
        for (const auto& w : waves) v += w.amplitude * std::sin(w.wavenumber * s + w.phase);
        return v;
    }
    double at(const Eigen::Vector2d& p) const {
        double v = 0.0;
        for (const auto& w : waves) {
            v += w.amplitude * std::sin(w.wavenumber * w.direction.dot(p) + w.phase);
        }
        return v;
    }
    // Waves of the given wavelengths whose derivative never exceeds `max_slope`.
    static Waves withMaxSlope(const std::vector<double>& wavelengths, double max_slope, Rng& rng) {
        Waves out;
        for (const double wl : wavelengths) {
            const double k = 2.0 * kPi / wl;
            const double a = rng.uniform(0.5, 1.0) * max_slope / wavelengths.size() / k;
            out.waves.push_back({a, k, rng.uniform(0.0, 2.0 * kPi)});
        }
        return out;
    }
};

// The road's centre line (integrated from a curvature-bounded heading), its grade profile and
// the hills beside it; height(s, l) is the terrain l metres left of the centre line.
class RuralTerrain {
public:
    RuralTerrain(const RuralConfig& c, Rng& rng) : c_(c) {
        heading_ = Waves::withMaxSlope({1100.0, 1700.0, 2600.0}, 1.0 / c.min_curve_radius, rng);
        grade_ = Waves::withMaxSlope({600.0, 1400.0}, c.max_grade, rng);
        const double weights[] = {0.4, 0.3, 0.2, 0.1};
        const double wavelengths[] = {320.0, 190.0, 110.0, 60.0};
        for (int m = 0; m < 4; ++m) {
            const double dir = rng.uniform(0.0, 2.0 * kPi);
            relief_.waves.push_back({c.terrain_relief * weights[m], 2.0 * kPi / wavelengths[m],
                                     rng.uniform(0.0, 2.0 * kPi),
                                     Eigen::Vector2d(std::cos(dir), std::sin(dir))});
        }
        // The centre line, 1 m steps (midpoint rule).
        const int n = static_cast<int>(std::ceil(c.length)) + 1;
        centre_.resize(n);
        centre_[0].setZero();
        for (int k = 1; k < n; ++k) {
            const double th = heading(k - 0.5);
            centre_[k] = centre_[k - 1] + Eigen::Vector2d(std::cos(th), std::sin(th));
        }
    }

    double heading(double s) const { return heading_.at(s); }
    Eigen::Vector2d left(double s) const {
        const double th = heading(s);
        return {-std::sin(th), std::cos(th)};
    }
    Eigen::Vector2d centre(double s) const {
        s = std::clamp(s, 0.0, static_cast<double>(centre_.size() - 1));
        const auto k = std::min(static_cast<std::size_t>(s), centre_.size() - 2);
        const double f = s - static_cast<double>(k);
        return (1.0 - f) * centre_[k] + f * centre_[k + 1];
    }
    double roadHeight(double s) const { return grade_.at(s); }
    Eigen::Vector2d xy(double s, double l) const { return centre(s) + l * left(s); }

    // Flat road and shoulder, a ditch, then hills fading in over 20 m.
    double height(double s, double l) const {
        const double a = std::abs(l), edge = 0.5 * c_.road_width + 1.0;
        const double z = roadHeight(s);
        if (a <= edge) return z;
        if (a <= edge + 1.2) return z - 0.6 * (a - edge) / 1.2;
        if (a <= edge + 2.5) return z - 0.6 * (edge + 2.5 - a) / 1.3;
        const double x = std::min((a - edge - 2.5) / 20.0, 1.0);
        const double fade = x * x * (3.0 - 2.0 * x);  // smoothstep
        return z + fade * relief_.at(xy(s, l));
    }
    Eigen::Vector3d point(double s, double l) const {
        const Eigen::Vector2d p = xy(s, l);
        return {p.x(), p.y(), height(s, l)};
    }

private:
    const RuralConfig& c_;
    Waves heading_, grade_, relief_;
    std::vector<Eigen::Vector2d> centre_;
};

class RuralBuilder {
public:
    RuralBuilder(const RuralConfig& c, std::uint64_t seed)
        : c_(c), rng_(deriveSeed(seed, kWorldStream)), terrain_(c, rng_), b_(world_.static_mesh) {}

    World build() {
        world_.name = "rural";
        addTerrain();
        addVegetation();
        addHouses();
        addPoles();
        addGuardRails();
        addRoute();
        world_.alignFoliage();
        return std::move(world_);
    }

private:
    // A grid of stations every 2 m by lateral offsets, dense at the road, sparse far away.
    void addTerrain() {
        const double r = 0.5 * c_.road_width;
        std::vector<double> side = {0.5 * r, r, r + 1.0, r + 2.2, r + 3.5};
        for (double a = r + 6.0; a < c_.corridor_half_width; a *= 1.35) side.push_back(a);
        side.push_back(c_.corridor_half_width);
        std::vector<double> laterals;
        for (auto it = side.rbegin(); it != side.rend(); ++it) laterals.push_back(-*it);
        laterals.push_back(0.0);
        laterals.insert(laterals.end(), side.begin(), side.end());

        const int stations = static_cast<int>(std::floor(c_.length / 2.0)) + 1;
        const int cols = static_cast<int>(laterals.size());
        const int first = static_cast<int>(world_.static_mesh.vertices.size());
        for (int k = 0; k < stations; ++k) {
            for (const double l : laterals) b_.addVertex(terrain_.point(2.0 * k, l));
        }
        // Stations run forwards, laterals from right (-) to left (+), so (k, j) (k+1, j)
        // (k+1, j+1) is counter-clockwise seen from above.
        for (int k = 0; k + 1 < stations; ++k) {
            for (int j = 0; j + 1 < cols; ++j) {
                const int a = first + k * cols + j, d = a + cols;
                b_.addTriangle(a, d, d + 1);
                b_.addTriangle(a, d + 1, a + 1);
            }
        }
    }

    // A random spot beside the road: arc length and signed lateral offset, more often near
    // the road than far from it (hedgerows, tree-lined verges).
    Eigen::Vector2d spot(double min_lateral, double max_lateral) {
        const double s = rng_.uniform(20.0, c_.length - 20.0);
        const double u = rng_.uniform();
        const double l =
            (min_lateral + (max_lateral - min_lateral) * u * u) * (rng_.chance(0.5) ? 1.0 : -1.0);
        return {s, l};
    }

    void addVegetation() {
        const double r = 0.5 * c_.road_width;
        // Woods: the density of trees rises and falls along the road.
        const double phase = rng_.uniform(0.0, 2.0 * kPi);
        auto woods = [&](double s) {
            return 0.25 + 0.75 * std::max(0.0, std::sin(s / 60.0 + phase));
        };
        const int candidates = static_cast<int>(2.0 * c_.trees * c_.length / 100.0);
        for (int i = 0; i < candidates; ++i) {
            const Eigen::Vector2d p = spot(r + 6.0, c_.corridor_half_width - 6.0);
            if (!rng_.chance(0.5 * woods(p.x()))) continue;
            world_.markFoliage(
                addTree(b_, terrain_.point(p.x(), p.y()), rng_.uniform(5.0, 14.0), 3.5, rng_));
        }
        const int bushes = static_cast<int>(c_.bushes * c_.length / 100.0);
        for (int i = 0; i < bushes; ++i) {
            const Eigen::Vector2d p = spot(r + 3.0, r + 14.0);
            const Eigen::Vector3d g = terrain_.point(p.x(), p.y()) - Eigen::Vector3d(0, 0, 0.2);
            world_.markFoliage(addBush(b_, g, rng_.uniform(0.5, 1.4), rng_));
        }
    }

    void addHouses() {
        if (c_.house_spacing <= 0.0) return;
        for (double s = 0.5 * c_.house_spacing; s < c_.length - 40.0;
             s += c_.house_spacing * rng_.uniform(0.6, 1.4)) {
            const double l = rng_.uniform(20.0, 45.0) * (rng_.chance(0.5) ? 1.0 : -1.0);
            const double length = rng_.uniform(9.0, 15.0), width = rng_.uniform(7.0, 10.0);
            const double heading = terrain_.heading(s) + (rng_.chance(0.5) ? 0.0 : 0.5 * kPi) +
                                   rng_.uniform(-0.2, 0.2);
            // Sink the house to the lowest ground under it, so that no wall floats.
            double base = terrain_.height(s, l), top = base;
            const double reach = 0.5 * std::max(length, width) + 0.5;
            for (const double ds : {-reach, 0.0, reach}) {
                for (const double dl : {-reach, 0.0, reach}) {
                    const double h = terrain_.height(s + ds, l + dl);
                    base = std::min(base, h);
                    top = std::max(top, h);
                }
            }
            const Eigen::Vector2d xy = terrain_.xy(s, l);
            addHouse(b_, {xy.x(), xy.y(), base - 0.3}, heading, length, width,
                     (top - base) + 0.3 + rng_.uniform(2.8, 5.5), rng_.uniform(2.0, 3.5));
        }
    }

    void addPoles() {
        if (c_.pole_spacing <= 0.0) return;
        const double l = 0.5 * c_.road_width + 4.5;
        for (double s = 10.0; s < c_.length - 10.0; s += c_.pole_spacing) {
            addUtilityPole(b_, terrain_.point(s, l), terrain_.heading(s), 8.5);
        }
    }

    // Guard rails on some 200 m stretches: posts every 4 m and a rail between them.
    void addGuardRails() {
        const double a = 0.5 * c_.road_width + 0.8;
        for (double s0 = 100.0; s0 + 200.0 < c_.length; s0 += 200.0) {
            if (!rng_.chance(0.3)) continue;
            const double l = rng_.chance(0.5) ? a : -a;
            for (double s = s0; s + 4.0 <= s0 + 200.0; s += 4.0) {
                const Eigen::Vector3d p = terrain_.point(s, l), q = terrain_.point(s + 4.0, l);
                b_.addBox(p - Eigen::Vector3d(0, 0, 0.3), {0.1, 0.1, 1.05}, terrain_.heading(s));
                const Eigen::Vector3d mid = 0.5 * (p + q) + Eigen::Vector3d(0, 0, 0.45);
                const double heading = std::atan2(q.y() - p.y(), q.x() - p.x());
                b_.addBox(mid, {(q - p).norm(), 0.06, 0.3}, heading, true);
            }
        }
    }

    // The right-hand lane, 0.5 m steps.
    void addRoute() {
        const double l = -0.25 * c_.road_width;
        std::vector<Eigen::Vector3d> points;
        for (double s = 0.0; s <= c_.length; s += 0.5) points.push_back(terrain_.point(s, l));
        world_.route = std::make_shared<RoadPath>(std::move(points), false);
        world_.route_start = 50.0;
    }

    const RuralConfig& c_;
    Rng rng_;
    RuralTerrain terrain_;
    World world_;
    MeshBuilder b_;
};

}  // namespace

World buildRuralWorld(const RuralConfig& config, std::uint64_t seed) {
    return RuralBuilder(config, seed).build();
}

}  // namespace lidarmesh::sim
