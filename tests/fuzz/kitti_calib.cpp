// KITTI calib.txt, the "Tr:" line (io/kitti_sequence.hpp: parseKittiCalibration).
#include "io/kitti_sequence.hpp"
#include "support/fuzz_target.hpp"

void lidarmesh::fuzz::fuzzOne(const std::string& bytes) {
    parseKittiCalibration(bytes, "calib.txt");
}
