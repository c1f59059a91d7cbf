#include "sim/bag_output.hpp"

#include <filesystem>

#include "core/error.hpp"
#include "io/trajectory_io.hpp"

namespace lidarmesh::sim {

namespace fs = std::filesystem;

BagOutput::BagOutput(const std::string& dir, const SE3& world_to_output,
                     const OutputOptions& options)
    : SequenceOutput(dir, world_to_output) {
    const fs::path bag = fs::path(dir) / kBagName;
    if (fs::exists(bag) && !fs::exists(fs::path(dir) / "simulation.yaml")) {
        throw DataError(bag.string() +
                        " exists and lidarmesh simulate did not write it; choose another "
                        "output folder");
    }
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw DataError(dir + ": cannot create the output folder: " + ec.message());
    bag_.emplace(bag.string(), options.bag_topic, parsePointLayout(options.bag_layout));
}

void BagOutput::writeScan(std::size_t index, const Scan& scan) {
    if (index != bag_->messages()) {
        throw DataError(root_ + "/" + kBagName + ": frame " + std::to_string(index) +
                        " written out of order (expected frame " +
                        std::to_string(bag_->messages()) + ")");
    }
    bag_->write(scan);
}

void BagOutput::writePoses(const Trajectory& world_poses) {
    writeKittiPoses((fs::path(root_) / kBagPosesName).string(), toOutput(world_poses));
    bag_->commit();
}

}  // namespace lidarmesh::sim
