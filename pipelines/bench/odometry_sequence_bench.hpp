#pragma once
// `lidarmesh bench odometry`: after the stage benchmarks, the whole pipeline of a YAML file over
// a simulated sequence, reporting each stage's median and 95th-percentile ms a frame, the
// frames per second, and the error against the ground truth.

#include <string>

namespace lidarmesh::bench {

struct OdometrySequenceOptions {
    std::string config = "configs/ablations/puma_async.yaml";
    std::string world = "city";
    std::string sensor = "hdl64";
    int frames = 100;
    int seed = 1;
};

// Prints the report; returns the process exit code.
int runOdometrySequence(const OdometrySequenceOptions& options);

}  // namespace lidarmesh::bench
