#include "pipelines/odometry/icp_trace_file.hpp"

#include <cerrno>
#include <cstdio>

#include "core/error.hpp"
#include "io/write_error.hpp"

namespace lidarmesh {

IcpTraceFile::IcpTraceFile(const std::string& path) : path_(path), out_(path) {
    if (!out_) throw DataError(writeErrorMessage(path_, "create it", errno));
    out_ << "frame,status,iteration,pairs,kept,moved,added,dropped,cost,rmse,step_m,step_deg\n";
}

void IcpTraceFile::add(std::size_t frame, const std::string& status, const SolverTrace& trace) {
    char line[256];
    for (std::size_t k = 0; k < trace.iterations.size(); ++k) {
        const SolverIteration& it = trace.iterations[k];
        std::snprintf(line, sizeof(line), "%zu,%s,%zu,%zu,%zu,%zu,%zu,%zu,%.6g,%.6g,%.6g,%.6g\n",
                      frame, status.c_str(), k + 1, it.pairs, it.kept, it.moved, it.added,
                      it.dropped, it.cost, it.rmse, it.step_m, it.step_deg);
        out_ << line;
    }
    errno = 0;
    out_.flush();
    if (!out_) throw DataError(writeErrorMessage(path_, "write it", errno));
}

}  // namespace lidarmesh
