#pragma once
// A synthetic scan for the solver's tests: points on the floor, two walls and a box of a room,
// sampled at random, with exact normals, so that every direction of motion is constrained.

#include <random>

#include "core/point_cloud.hpp"

namespace lidarmesh::test {

// `per_surface` points on each of the five surfaces, drawn from `rng`.
inline PointCloud roomScan(std::mt19937& rng, int per_surface) {
    PointCloud c;
    std::uniform_real_distribution<double> u(-8.0, 8.0), h(0.0, 3.0), b(0.0, 1.0);
    for (int i = 0; i < per_surface; ++i) {
        c.points.emplace_back(u(rng), u(rng), 0.0);
        c.normals.emplace_back(0, 0, 1);
        c.points.emplace_back(8.0, u(rng), h(rng));
        c.normals.emplace_back(-1, 0, 0);
        c.points.emplace_back(u(rng), 8.0, h(rng));
        c.normals.emplace_back(0, -1, 0);
        c.points.emplace_back(2.0 + b(rng), -3.0, b(rng));
        c.normals.emplace_back(0, 1, 0);
        c.points.emplace_back(2.0, -3.0 - b(rng), b(rng));
        c.normals.emplace_back(1, 0, 0);
    }
    return c;
}

}  // namespace lidarmesh::test
