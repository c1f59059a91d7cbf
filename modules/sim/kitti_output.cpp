#include "sim/kitti_output.hpp"

#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/kitti_sequence.hpp"
#include "io/trajectory_io.hpp"

namespace lidarmesh::sim {

namespace fs = std::filesystem;

KittiOutput::KittiOutput(const std::string& dir, const SE3& world_to_output)
    : SequenceOutput(dir, world_to_output),
      sequence_((fs::path(dir) / "sequences" / "00").string()) {
    std::error_code ec;
    if (fs::exists(fs::path(sequence_) / "velodyne")) {
        if (!fs::exists(fs::path(root_) / "simulation.yaml")) {
            throw DataError(dir +
                            " already holds a KITTI sequence 00 that lidarmesh simulate "
                            "did not write; choose another output folder");
        }
        for (const char* sub : {"velodyne", "timestamps", "pixels", "image_size.txt"}) {
            fs::remove_all(fs::path(sequence_) / sub, ec);
        }
    }
    fs::create_directories(fs::path(root_) / "poses", ec);
    fs::create_directories(sequence_, ec);
    if (ec) throw DataError(dir + ": cannot create the output folders: " + ec.message());
}

void KittiOutput::writeScan(std::size_t index, const Scan& scan) {
    writeKittiScan(sequence_, index, scan);
}

void KittiOutput::writePoses(const Trajectory& world_poses) {
    writeKittiPoses((fs::path(root_) / "poses" / "00.txt").string(), toOutput(world_poses));
    // The LiDAR is KITTI's "camera": poses/00.txt is in the LiDAR frame.
    writeTextFile(sequence_ + "/calib.txt", "Tr: 1 0 0 0 0 1 0 0 0 0 1 0\n");
    std::string times;
    char line[32];
    for (const double stamp : world_poses.stamps) {
        std::snprintf(line, sizeof line, "%e\n", stamp);
        times += line;
    }
    writeTextFile(sequence_ + "/times.txt", times);
}

}  // namespace lidarmesh::sim
