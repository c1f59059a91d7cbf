#pragma once
// icp_trace.csv (`lidarmesh run --icp-trace`): one row per ICP iteration of every frame,
//   frame,status,iteration,pairs,kept,moved,added,dropped,cost,rmse,step_m,step_deg
// with the columns of SolverIteration (registration/solver_trace.hpp). What it is for: the
// profile of one frame's iterations - whether the pairs flip between two sets near the
// optimum (moved, added, dropped stay high while the cost stays flat), the step stalls at a
// floor, or the pairs thin out as the estimate moves.

#include <cstddef>
#include <fstream>
#include <string>

#include "registration/solver_trace.hpp"

namespace lidarmesh {

class IcpTraceFile {
public:
    explicit IcpTraceFile(const std::string& path);
    void add(std::size_t frame, const std::string& status, const SolverTrace& trace);

private:
    std::string path_;
    std::ofstream out_;
};

}  // namespace lidarmesh
