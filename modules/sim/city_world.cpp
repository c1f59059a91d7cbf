#include "sim/city_world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "sim/building.hpp"
#include "sim/mesh_builder.hpp"
#include "sim/props.hpp"
#include "sim/random.hpp"
#include "sim/street_clutter.hpp"

namespace lidarmesh::sim {

void CityConfig::validate(const ConfigNode& node) const {
    require(street_width >= 10.0, node, "street_width", ">= 10 (two lanes, two parking lanes)",
            street_width);
    require(sidewalk_width >= 2.0, node, "sidewalk_width", ">= 2", sidewalk_width);
    require(curb_height >= 0.0 && curb_height <= 0.5, node, "curb_height", "in [0, 0.5]",
            curb_height);
    require(building_depth >= 6.0, node, "building_depth", ">= 6", building_depth);
    const double inner = std::min(block_length, block_depth) - street_width - 2 * sidewalk_width;
    require(inner >= 2 * building_depth + 10.0, node, "block_depth",
            "large enough for two rows of buildings and a courtyard (>= 2 building_depth + 10 + "
            "street_width + 2 sidewalk_width)",
            std::min(block_length, block_depth));
    require(min_floors >= 1, node, "min_floors", ">= 1", min_floors);
    require(max_floors >= min_floors && max_floors <= 30, node, "max_floors", "in [min_floors, 30]",
            max_floors);
    require(parked_cars >= 0.0 && parked_cars <= 1.0, node, "parked_cars", "in [0, 1]",
            parked_cars);
    require(tree_spacing == 0.0 || tree_spacing >= 4.0, node, "tree_spacing", "0 or >= 4",
            tree_spacing);
    require(lamp_spacing == 0.0 || lamp_spacing >= 8.0, node, "lamp_spacing", "0 or >= 8",
            lamp_spacing);
    require(corner_radius >= 3.0 && corner_radius <= 0.5 * street_width + 4.0, node,
            "corner_radius", "in [3, street_width / 2 + 4]", corner_radius);
    require(moving_cars >= 0 && moving_cars <= 60, node, "moving_cars", "in [0, 60]", moving_cars);
    require(moving_car_speed > 0.0 && moving_car_speed <= 30.0, node, "moving_car_speed",
            "in (0, 30]", moving_car_speed);
    require(clutter >= 0.0 && clutter <= 40.0, node, "clutter", "in [0, 40] per 100 m", clutter);
}

namespace {

constexpr int kFirstLine = -1, kLastLine = 4;  // street lines; blocks lie between them
constexpr double kParkingLane = 2.5;           // m, each side of the street
constexpr double kSideEndMargin = 3.0;         // m of a block side's ends kept free of furniture

// One side of a block as seen from its street: u runs along the curb from left to right,
// d away from the curb into the street (negative: onto the sidewalk).
struct BlockSide {
    Eigen::Vector2d start, along, outward;
    double length;
    bool owns_corners;  // the x-facing sides' building rows run through the block corners

    Eigen::Vector2d at(double u, double d) const { return start + u * along + d * outward; }
    double heading(const Eigen::Vector2d& dir) const { return std::atan2(dir.y(), dir.x()); }
};

std::array<BlockSide, 4> sidesOf(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
    const Eigen::Vector2d ex(1, 0), ey(0, 1);
    const double lx = hi.x() - lo.x(), ly = hi.y() - lo.y();
    return {{{lo, ex, -ey, lx, true},
             {{hi.x(), lo.y()}, ey, ex, ly, false},
             {hi, -ex, ey, lx, true},
             {{lo.x(), hi.y()}, -ey, -ex, ly, false}}};
}

Eigen::Vector3d onGround(const Eigen::Vector2d& p, double z) { return {p.x(), p.y(), z}; }

// What stands on a sidewalk, as a circle around its foot.
struct Footprint {
    Eigen::Vector2d centre;
    double radius;
};

class CityBuilder {
public:
    CityBuilder(const CityConfig& c, std::uint64_t seed)
        : c_(c),
          rng_(deriveSeed(seed, kWorldStream)),
          clutter_rng_(deriveSeed(seed, kClutterStream)),
          b_(world_.static_mesh) {}

    World build() {
        world_.name = "city";
        addGround();
        for (int i = kFirstLine; i < kLastLine; ++i) {
            for (int j = kFirstLine; j < kLastLine; ++j) addBlock(i, j);
        }
        addRoutes();
        addMovingCars();
        // Clutter last and from its own stream: with or without it, the rest is the same mesh.
        addSidewalkClutter();
        world_.alignFoliage();
        return std::move(world_);
    }

private:
    double lineX(int i) const { return i * c_.block_length; }
    double lineY(int j) const { return j * c_.block_depth; }

    void addGround() {
        const double margin = 60.0;
        const double x0 = lineX(kFirstLine) - margin, x1 = lineX(kLastLine) + margin;
        const double y0 = lineY(kFirstLine) - margin, y1 = lineY(kLastLine) + margin;
        b_.addQuad({x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0});
    }

    // The loop the vehicle drives: streets 0..3 of both directions, less the block (2, 2).
    std::vector<Eigen::Vector2d> loopCorners() const {
        return {{lineX(0), lineY(0)}, {lineX(3), lineY(0)}, {lineX(3), lineY(2)},
                {lineX(2), lineY(2)}, {lineX(2), lineY(3)}, {lineX(0), lineY(3)}};
    }

    // Streets of the loop's area get parked cars; the outer ring stays clear.
    bool nearLoop(const Eigen::Vector2d& p) const {
        const double m = c_.street_width;
        return p.x() > lineX(0) - m && p.x() < lineX(3) + m && p.y() > lineY(0) - m &&
               p.y() < lineY(3) + m;
    }

    // The curbs of block (i, j): its lower and upper corner.
    std::pair<Eigen::Vector2d, Eigen::Vector2d> blockCurbs(int i, int j) const {
        const double half = 0.5 * c_.street_width;
        return {{lineX(i) + half, lineY(j) + half}, {lineX(i + 1) - half, lineY(j + 1) - half}};
    }

    void addBlock(int i, int j) {
        const double half = 0.5 * c_.street_width;
        const auto [lo, hi] = blockCurbs(i, j);
        // The sidewalk slab; its sides are the curbs.
        b_.addBox(onGround(0.5 * (lo + hi), 0.0),
                  {hi.x() - lo.x(), hi.y() - lo.y(), c_.curb_height}, 0.0);
        for (const BlockSide& side : sidesOf(lo, hi)) {
            addBuildingRow(side);
            addStreetFurniture(side);
            const Eigen::Vector2d street = side.at(0.5 * side.length, half);
            if (nearLoop(street)) addParkedCars(side);
        }
    }

    void addBuildingRow(const BlockSide& side) {
        const double sw = c_.sidewalk_width, depth = c_.building_depth;
        const double row_start = side.owns_corners ? sw : sw + depth;
        const double row_end = side.length - row_start;
        double u = row_start;
        while (row_end - u > 1.0) {
            double width = rng_.uniform(8.0, 22.0);
            if (row_end - (u + width) < 8.0) width = row_end - u;  // the last one fills the row
            const double setback = rng_.chance(0.25) ? rng_.uniform(0.3, 1.5) : 0.0;
            Building building;
            const Eigen::Vector2d a = side.at(u, -sw - setback),
                                  bb = side.at(u + width, -sw - depth);
            building.min = a.cwiseMin(bb);
            building.max = a.cwiseMax(bb);
            building.base = c_.curb_height;
            building.style = FacadeStyle::random(rng_);
            const int floors = rng_.uniformInt(c_.min_floors, c_.max_floors);
            building.height = floors * building.style.floor_height + rng_.uniform(0.4, 1.2);
            const int front = Building::sideFacing(side.outward);
            building.facade[front] = true;
            building.door_side = front;
            // Corner buildings face both streets.
            if (side.owns_corners && u == row_start) {
                building.facade[Building::sideFacing(-side.along)] = true;
            }
            if (side.owns_corners && u + width >= row_end) {
                building.facade[Building::sideFacing(side.along)] = true;
            }
            addBuilding(b_, building, rng_);
            u += width;
            // Now and then a gap: a fenced yard or an open passage.
            if (row_end - u > 14.0 && rng_.chance(0.15)) {
                const double gap = rng_.uniform(4.0, 8.0);
                if (rng_.chance(0.6)) {
                    addFence(b_, onGround(side.at(u, -sw - 0.1), c_.curb_height),
                             onGround(side.at(u + gap, -sw - 0.1), c_.curb_height), 1.6);
                }
                u += gap;
            }
        }
    }

    void addStreetFurniture(const BlockSide& side) {
        const double z = c_.curb_height;
        std::vector<double> lamps;
        if (c_.lamp_spacing > 0.0) {
            for (double u = 0.5 * c_.lamp_spacing; u < side.length - kSideEndMargin;
                 u += c_.lamp_spacing) {
                lamps.push_back(u);
                addStreetLamp(b_, onGround(side.at(u, -0.4), z), side.heading(side.outward), 6.5,
                              1.8);
                furniture_.push_back({side.at(u, -0.4), 0.1});
            }
        }
        if (c_.tree_spacing > 0.0) {
            for (double u = c_.tree_spacing; u < side.length - kSideEndMargin;
                 u += c_.tree_spacing) {
                const double ut = u + rng_.uniform(-1.5, 1.5);
                const bool by_lamp = std::any_of(lamps.begin(), lamps.end(),
                                                 [&](double l) { return std::abs(l - ut) < 2.0; });
                if (by_lamp || rng_.chance(0.2)) continue;
                world_.markFoliage(
                    addTree(b_, onGround(side.at(ut, -1.3), z), rng_.uniform(5.0, 9.0), 2.0, rng_));
                furniture_.push_back({side.at(ut, -1.3), 0.4});  // the trunk, at most 0.35 m
            }
        }
        // Street signs by the corners, facing the traffic that approaches them.
        if (rng_.chance(0.35)) {
            addSign(b_, onGround(side.at(side.length - 2.5, -0.5), z), side.heading(-side.along));
            furniture_.push_back({side.at(side.length - 2.5, -0.5), 0.05});
        }
        if (rng_.chance(0.35)) {
            addSign(b_, onGround(side.at(2.5, -0.5), z), side.heading(side.along));
            furniture_.push_back({side.at(2.5, -0.5), 0.05});
        }
    }

    // city.clutter objects per 100 m of every block side.
    void addSidewalkClutter() {
        if (c_.clutter <= 0.0) return;
        for (int i = kFirstLine; i < kLastLine; ++i) {
            for (int j = kFirstLine; j < kLastLine; ++j) {
                const auto [lo, hi] = blockCurbs(i, j);
                for (const BlockSide& side : sidesOf(lo, hi)) {
                    const int n = static_cast<int>(std::lround(c_.clutter * side.length / 100.0));
                    for (int k = 0; k < n; ++k) placeClutter(side, randomClutter(clutter_rng_));
                }
            }
        }
    }

    // `object` somewhere on the strip of sidewalk within 2 m of the curb, kClearance from the
    // furniture and the other clutter; left out if a few tries find no free spot.
    void placeClutter(const BlockSide& side, const ClutterObject& object) {
        constexpr double kClearance = 0.3, kNearCurb = 0.3;
        constexpr int kTries = 8;
        const double strip = std::min(2.0, c_.sidewalk_width - 1.0);
        const double r = object.radius(), half_depth = 0.5 * object.size.y();
        for (int attempt = 0; attempt < kTries; ++attempt) {
            const double u =
                clutter_rng_.uniform(kSideEndMargin + r, side.length - kSideEndMargin - r);
            const double d = -clutter_rng_.uniform(kNearCurb + half_depth, strip - half_depth);
            const Eigen::Vector2d p = side.at(u, d);
            if (!clearOfFurniture(p, r + kClearance)) continue;
            const std::size_t first = b_.numTriangles();
            addClutter(b_, object, onGround(p, c_.curb_height), side.heading(side.along));
            world_.clutter.push_back({first, b_.numTriangles()});
            furniture_.push_back({p, r});
            return;
        }
    }

    bool clearOfFurniture(const Eigen::Vector2d& p, double distance) const {
        return std::none_of(furniture_.begin(), furniture_.end(), [&](const Footprint& f) {
            return (f.centre - p).norm() < f.radius + distance;
        });
    }

    void addParkedCars(const BlockSide& side) {
        if (c_.parked_cars <= 0.0) return;
        // Right-hand traffic: a car parked at this curb has it on its right.
        const Eigen::Vector2d forward(side.outward.y(), -side.outward.x());
        const double heading = side.heading(forward);
        double u = 6.0;
        while (true) {
            const TriangleMesh car = makeCar(rng_);
            double length = 0.0;
            for (const auto& v : car.vertices) length = std::max(length, 2.0 * std::abs(v.x()));
            const double gap = rng_.uniform(0.8, 3.0);
            if (u + gap + length > side.length - 6.0) break;
            u += gap;
            if (rng_.chance(c_.parked_cars)) {
                const Eigen::Vector2d centre = side.at(u + 0.5 * length, 1.25);
                Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
                pose.translate(onGround(centre, 0.0));
                pose.rotate(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()));
                b_.addMesh(car, pose);
            }
            u += length;
        }
    }

    void addRoutes() {
        // Centre of the right-hand travel lane, between the centre line and the parking lane.
        const double lane_offset = 0.5 * (0.5 * c_.street_width - kParkingLane);
        world_.route = std::make_shared<RoadPath>(
            RoadPath::roundedLoop(loopCorners(), lane_offset, c_.corner_radius));
        // Start mid-way along the west street, heading south towards the first corner.
        world_.route_start = world_.route->length() - 0.5 * (3 * c_.block_depth);
        std::vector<Eigen::Vector2d> reversed = loopCorners();
        std::reverse(reversed.begin(), reversed.end());
        opposite_lane_ = std::make_shared<RoadPath>(
            RoadPath::roundedLoop(reversed, lane_offset, c_.corner_radius));
    }

    // Cars on the opposite lane at one common speed, so that they never run into each other.
    void addMovingCars() {
        const int n = c_.moving_cars;
        if (n == 0) return;
        const double spacing = opposite_lane_->length() / n;
        for (int k = 0; k < n; ++k) {
            MovingObject car;
            car.mesh = makeCar(rng_);
            car.path = opposite_lane_;
            car.start = k * spacing + rng_.uniform(0.0, 0.5 * spacing);
            car.speed = c_.moving_car_speed;
            world_.moving.push_back(std::move(car));
        }
    }

    const CityConfig& c_;
    Rng rng_;
    Rng clutter_rng_;
    World world_;
    MeshBuilder b_;
    std::shared_ptr<const RoadPath> opposite_lane_;
    std::vector<Footprint> furniture_;  // on the sidewalks, for keeping clutter clear of it
};

}  // namespace

World buildCityWorld(const CityConfig& config, std::uint64_t seed) {
    return CityBuilder(config, seed).build();
}

}  // namespace lidarmesh::sim
