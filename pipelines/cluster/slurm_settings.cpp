#include "pipelines/cluster/slurm_settings.hpp"

namespace lidarmesh {

std::vector<std::string> SlurmSettings::sbatchOptions() const {
    std::vector<std::string> out;
    if (!partition.empty()) out.push_back("--partition=" + partition);
    if (!time.empty()) out.push_back("--time=" + time);
    out.push_back("--cpus-per-task=" + std::to_string(cpus_per_run));
    if (!mem_per_run.empty()) out.push_back("--mem=" + mem_per_run);
    return out;
}

}  // namespace lidarmesh
