#pragma once
// Scan Context (Kim and Kim, "Scan Context: Egocentric Spatial Descriptor for Place Recognition
// within 3D Point Cloud Map", IROS 2018): the points around the sensor binned into `rings`
// rings (radius up to `max_range`) x `sectors` sectors (azimuth), each bin the greatest height
// of its points (Sec. III-A, Eq. 2), empty bins 0. A yaw of the sensor shifts the columns, so
// two descriptors are compared under the best column shift (Eq. 6), which also gives the yaw
// between the two scans. The ring key (Sec. III-C) is rotation invariant: one number a ring, the
// mean of its row (the authors' code; the paper's occupancy ratio says less in a city where
// every ring is full), searched first to pick candidates.

#include <vector>

#include <Eigen/Core>

namespace lidarmesh {

struct ScanContextParams {
    int rings = 20;
    int sectors = 60;
    double max_range = 80.0;  // m
    // Added to every height so that the ground (about -1.73 m from an HDL-64E on a car) is
    // above 0, the value of an empty bin.
    double height_offset = 2.0;  // m
};

struct ScanContext {
    int rings = 0, sectors = 0;
    std::vector<double> bins;  // row-major: ring r, sector s at r * sectors + s
    std::vector<double> ring_key;
    double at(int r, int s) const { return bins[static_cast<std::size_t>(r * sectors + s)]; }
};

// The descriptor of `points`, expressed in a gravity-aligned frame at the sensor (x forward,
// z up). Sector 0 starts at azimuth -pi.
ScanContext makeScanContext(const std::vector<Eigen::Vector3d>& points,
                            const ScanContextParams& params);

struct ScanContextMatch {
    double distance = 1.0;  // in [0, 1]: the mean cosine distance of the columns, Eq. (5)
    int shift = 0;          // columns of `query` moved by `shift` match `candidate`
    // The yaw of the query's frame relative to the candidate's [rad], from the shift.
    double yaw = 0.0;
};

// Eq. (5)-(6): the column shift of `query` that matches `candidate` best. Columns empty in
// either are left out of the mean (the authors' code); with none in common the distance is 1.
ScanContextMatch matchScanContexts(const ScanContext& query, const ScanContext& candidate);

}  // namespace lidarmesh
