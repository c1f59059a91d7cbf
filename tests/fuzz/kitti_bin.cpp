// KITTI Velodyne .bin scans (io/scan_file.hpp: parseKittiBin, what readKittiBin reads).
#include "io/scan_file.hpp"
#include "support/fuzz_target.hpp"

void lidarmesh::fuzz::fuzzOne(const std::string& bytes) { parseKittiBin(bytes, "scan.bin"); }
