#include "sim/facade.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lidarmesh::sim {

namespace {

struct Opening {
    double u0, u1, v0, v1;  // along the facade and up, metres from its bottom-left corner
};

// The facade's own frame: p(u, v, w) = origin + u along + v up + w outward.
struct FacadeFrame {
    Eigen::Vector3d origin, along, up = Eigen::Vector3d::UnitZ(), outward;
    FacadeFrame(const Eigen::Vector3d& o, const Eigen::Vector3d& a)
        : origin(o), along(a), outward(a.cross(Eigen::Vector3d::UnitZ())) {}
    Eigen::Vector3d operator()(double u, double v, double w = 0.0) const {
        return origin + u * along + v * up + w * outward;
    }
};

// The wall minus the openings: cut the rectangle along every opening edge into a grid and
// emit, row by row, each run of cells that is wall as one quad.
void addWallWithHoles(MeshBuilder& b, const FacadeFrame& f, double width, double height,
                      const std::vector<Opening>& openings) {
    std::vector<double> us = {0.0, width}, vs = {0.0, height};
    for (const auto& o : openings) {
        us.insert(us.end(), {o.u0, o.u1});
        vs.insert(vs.end(), {o.v0, o.v1});
    }
    auto unique_sorted = [](std::vector<double>& x) {
        std::sort(x.begin(), x.end());
        x.erase(std::unique(x.begin(), x.end()), x.end());
    };
    unique_sorted(us);
    unique_sorted(vs);
    auto isHole = [&](double u, double v) {
        for (const auto& o : openings) {
            if (u > o.u0 && u < o.u1 && v > o.v0 && v < o.v1) return true;
        }
        return false;
    };
    for (std::size_t r = 0; r + 1 < vs.size(); ++r) {
        const double v0 = vs[r], v1 = vs[r + 1], vm = 0.5 * (v0 + v1);
        std::size_t c = 0;
        while (c + 1 < us.size()) {
            if (isHole(0.5 * (us[c] + us[c + 1]), vm)) {
                ++c;
                continue;
            }
            std::size_t end = c + 1;
            while (end + 1 < us.size() && !isHole(0.5 * (us[end] + us[end + 1]), vm)) ++end;
            b.addQuad(f(us[c], v0), f(us[end], v0), f(us[end], v1), f(us[c], v1));
            c = end;
        }
    }
}

// The four reveals of an opening and the pane at its back.
void addRecess(MeshBuilder& b, const FacadeFrame& f, const Opening& o, double depth) {
    const double w = -depth;
    b.addQuad(f(o.u0, o.v0, w), f(o.u1, o.v0, w), f(o.u1, o.v1, w), f(o.u0, o.v1, w));  // pane
    b.addQuad(f(o.u0, o.v0), f(o.u1, o.v0), f(o.u1, o.v0, w), f(o.u0, o.v0, w));        // sill, up
    b.addQuad(f(o.u0, o.v1, w), f(o.u1, o.v1, w), f(o.u1, o.v1), f(o.u0, o.v1));        // lintel
    b.addQuad(f(o.u0, o.v0), f(o.u0, o.v0, w), f(o.u0, o.v1, w), f(o.u0, o.v1));        // left jamb
    b.addQuad(f(o.u1, o.v0, w), f(o.u1, o.v0), f(o.u1, o.v1), f(o.u1, o.v1, w));  // right jamb
}

void addBalcony(MeshBuilder& b, const FacadeFrame& f, double u_centre, double floor_v,
                double width) {
    const double depth = 1.2, slab = 0.15, rail = 1.0, bar = 0.05;
    const double heading = std::atan2(f.along.y(), f.along.x());
    b.addBox(f(u_centre, floor_v - slab, 0.5 * depth), {width, depth, slab}, heading, true);
    b.addBox(f(u_centre, floor_v, depth - 0.5 * bar), {width, bar, rail}, heading);
    for (const double side : {-1.0, 1.0}) {
        const double u = u_centre + side * (0.5 * width - 0.5 * bar);
        b.addBox(f(u, floor_v, 0.5 * (depth - bar)), {bar, depth - bar, rail}, heading);
    }
}

}  // namespace

FacadeStyle FacadeStyle::random(Rng& rng) {
    FacadeStyle s;
    s.floor_height = rng.uniform(3.0, 3.6);
    s.column_spacing = rng.uniform(2.6, 3.8);
    s.window_width = rng.uniform(0.9, std::min(1.8, s.column_spacing - 0.8));
    s.window_height = rng.uniform(1.2, 1.9);
    s.sill_height = rng.uniform(0.7, 1.0);
    s.recess = rng.uniform(0.15, 0.35);
    s.balcony_probability = rng.chance(0.4) ? rng.uniform(0.2, 0.6) : 0.0;
    return s;
}

void addPlainWall(MeshBuilder& b, const Eigen::Vector3d& origin, const Eigen::Vector3d& along,
                  double width, double height) {
    const FacadeFrame f(origin, along);
    b.addQuad(f(0, 0), f(width, 0), f(width, height), f(0, height));
}

void addFacade(MeshBuilder& b, const Eigen::Vector3d& origin, const Eigen::Vector3d& along,
               double width, double height, const FacadeStyle& style, bool with_door, Rng& rng) {
    const FacadeFrame f(origin, along);
    const double margin = 0.8;
    const int columns = static_cast<int>(std::floor((width - 2 * margin) / style.column_spacing));
    const int floors = static_cast<int>(std::floor((height - 0.6) / style.floor_height));
    if (columns < 1 || floors < 1) {
        addPlainWall(b, origin, along, width, height);
        return;
    }
    // Columns are centred on the facade.
    const double first_u = 0.5 * (width - (columns - 1) * style.column_spacing);
    const int door_column = with_door ? rng.uniformInt(0, columns - 1) : -1;
    std::vector<bool> balcony_column(columns);
    for (int c = 0; c < columns; ++c) balcony_column[c] = rng.chance(style.balcony_probability);

    std::vector<Opening> openings;
    std::vector<std::pair<double, double>> balconies;  // (u centre, floor height)
    for (int fl = 0; fl < floors; ++fl) {
        const double floor_v = fl * style.floor_height;
        for (int c = 0; c < columns; ++c) {
            const double u = first_u + c * style.column_spacing;
            double half = 0.5 * style.window_width;
            double v0 = floor_v + style.sill_height, v1 = v0 + style.window_height;
            if (fl == 0 && c == door_column) {
                half = 0.55;
                v0 = 0.0;
                v1 = 2.3;
            } else if (fl > 0 && balcony_column[c]) {
                v0 = floor_v + 0.05;  // a French window onto the balcony
                v1 = floor_v + std::min(2.3, style.floor_height - 0.4);
                balconies.emplace_back(u, floor_v);
            }
            v1 = std::min(v1, floor_v + style.floor_height - 0.3);
            openings.push_back({u - half, u + half, v0, v1});
        }
    }
    addWallWithHoles(b, f, width, height, openings);
    for (const auto& o : openings) addRecess(b, f, o, style.recess);
    for (const auto& [u, v] : balconies) addBalcony(b, f, u, v, style.window_width + 0.8);
}

}  // namespace lidarmesh::sim
