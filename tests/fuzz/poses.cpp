// Pose files (io/trajectory_io.hpp): the same text as KITTI poses, as TUM poses, and as either
// by its first line (readPoses, what --poses and the folder sources read).
#include "core/error.hpp"
#include "io/trajectory_io.hpp"
#include "support/fuzz_target.hpp"

void lidarmesh::fuzz::fuzzOne(const std::string& bytes) {
    // The format-specific readers first, each allowed its typed error; parsePoses decides
    // whether the input counts as valid (the seed corpus holds both formats).
    for (auto* parse : {&parseKittiPoses, &parseTumPoses}) {
        try {
            parse(bytes, "poses.txt");
        } catch (const Error&) {
        }
    }
    parsePoses(bytes, "poses.txt");
}
