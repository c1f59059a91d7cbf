#pragma once
// The few Slurm commands the experiment backend needs, run as child processes: sbatch to submit
// and squeue to see what is still queued. No Slurm library is linked: any cluster whose
// submit host has these commands on PATH will do.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lidarmesh {

// `s` quoted for a POSIX shell ('...' with embedded quotes escaped).
std::string shellQuote(const std::string& s);

struct CommandOutput {
    int exit_code = 0;   // 127: the command was not found
    std::string output;  // stdout and stderr
};
// Runs argv[0] (searched on PATH) with the arguments and waits for it.
CommandOutput runCommandCaptured(const std::vector<std::string>& argv);

// `sbatch --parsable ARGS...`: the job id. DataError with sbatch's own message if it fails.
std::string sbatch(const std::vector<std::string>& args);

// The jobs Slurm still holds, one entry per array element ("1234_5" -> "RUNNING"); nullopt
// (with the reason in `error`) when squeue cannot be asked.
std::optional<std::map<std::string, std::string>> queuedJobs(std::string* error = nullptr);

}  // namespace lidarmesh
