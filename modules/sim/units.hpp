#pragma once
// Angles: configuration files speak degrees, the code radians.

namespace lidarmesh::sim {

constexpr double kPi = 3.14159265358979323846;
constexpr double deg2rad(double degrees) { return degrees * kPi / 180.0; }
constexpr double rad2deg(double radians) { return radians * 180.0 / kPi; }

}  // namespace lidarmesh::sim
