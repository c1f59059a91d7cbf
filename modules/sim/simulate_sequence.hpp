#pragma once
// `lidarmesh simulate` as a library call: simulates a sequence and writes it in the KITTI
// odometry layout, so every KITTI reader takes it as it is (or, with OutputOptions::format
// "bag", the scans as DIR/drive.bag and the poses as DIR/poses.txt: see bag_output.hpp):
//
//   DIR/sequences/00/velodyne/NNNNNN.bin   scans (float32 x y z reflectance), sensor frame
//   DIR/sequences/00/timestamps/NNNNNN.bin per-point times (with motion distortion)
//   DIR/sequences/00/pixels/NNNNNN.bin     pixel indices and image_size.txt (ToF camera)
//   DIR/sequences/00/calib.txt             Tr: identity (the "camera" is the LiDAR)
//   DIR/sequences/00/times.txt             frame stamps [s]
//   DIR/poses/00.txt                       ground-truth poses, the first one the identity
//   DIR/world.ply                          the static world mesh
//   DIR/ground_truth.ply                   points on the observed surfaces (+ normals)
//   DIR/simulation.yaml                    the configuration (with the seed) and a summary
//
// Poses, world.ply and ground_truth.ply share one frame: the sensor's pose at frame 0.

#include <cstddef>
#include <functional>
#include <string>

#include "sim/sequence_output.hpp"
#include "sim/simulation_config.hpp"

namespace lidarmesh::sim {

struct SimulationSummary {
    std::size_t frames = 0;
    std::size_t points = 0;            // in all scans
    std::size_t static_triangles = 0;  // of world.ply
    std::size_t moving_objects = 0;
    std::size_t ground_truth_points = 0;
    double path_length = 0.0;   // m, sensor path over the sequence
    double seconds = 0.0;       // wall clock, all of it
    double scan_seconds = 0.0;  // of which ray casting the scans
};

// Called after each frame with (frames done, frames in all).
using FrameCallback = std::function<void(std::size_t, std::size_t)>;

SimulationSummary simulateSequence(const SimulationConfig& config, const std::string& out_dir,
                                   const FrameCallback& on_frame = {},
                                   const OutputOptions& output = {});

}  // namespace lidarmesh::sim
