// PCD scans (readScanFile on a .pcd: our header checks, then PCL's reader, which takes a file
// name, so the input goes through a scratch file).
#include "io/scan_file.hpp"
#include "support/fuzz_files.hpp"
#include "support/fuzz_target.hpp"

void lidarmesh::fuzz::fuzzOne(const std::string& bytes) {
    readScanFile(writeFile("scan.pcd", bytes));
}
