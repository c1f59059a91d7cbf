#include "sim/sensor_model.hpp"

namespace lidarmesh::sim {

void Measurement::clear() {
    // Keep the capacity of every buffer: clear() never frees.
    scan.points.clear();
    scan.normals.clear();
    scan.times.clear();
    scan.intensities.clear();
    scan.pixels.clear();
    scan.width = scan.height = 0;
    scan.origin.setZero();
    scan.stamp = 0.0;
    observed.clear();
}

}  // namespace lidarmesh::sim
