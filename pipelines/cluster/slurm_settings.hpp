#pragma once
// What each run of an experiment asks of a Slurm cluster (`lidarmesh experiment --backend
// slurm`): the experiment YAML's optional block
//
//   slurm: {partition: cpu, time: "02:00:00", cpus_per_run: 4, mem_per_run: 8G}
//
// each overridden by the command line's --partition, --time, --cpus-per-run, --mem-per-run.
// Empty values leave the choice to the cluster (its default partition, time limit, memory).

#include <string>
#include <vector>

#include "core/config.hpp"

namespace lidarmesh {

struct SlurmSettings : Config<SlurmSettings> {
    std::string partition;    // sbatch --partition
    std::string time;         // sbatch --time, e.g. "30" (minutes) or "1-00:00:00"
    int cpus_per_run = 1;     // sbatch --cpus-per-task
    std::string mem_per_run;  // sbatch --mem, e.g. 4G

    template <class V>
    void fields(V& v) {
        v("partition", partition, "Slurm partition (empty: the cluster's default)");
        v("time", time, "time limit of each run, as sbatch --time (empty: the partition's)");
        v("cpus_per_run", cpus_per_run, "CPUs of each run (sbatch --cpus-per-task)");
        v("mem_per_run", mem_per_run, "memory of each run, as sbatch --mem (empty: default)");
    }
    void validate(const ConfigNode& node) const {
        require(cpus_per_run >= 1, node, "cpus_per_run", "at least 1", cpus_per_run);
    }

    // The sbatch options these settings give, e.g. {"--cpus-per-task=4", "--mem=8G"}.
    std::vector<std::string> sbatchOptions() const;
};

}  // namespace lidarmesh
