#include "pipelines/cluster/slurm_client.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sstream>

#include "core/error.hpp"

extern char** environ;

namespace lidarmesh {

std::string shellQuote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

CommandOutput runCommandCaptured(const std::vector<std::string>& argv) {
    int fds[2];
    if (pipe(fds) != 0) throw DataError("cannot create a pipe for " + argv.at(0));
    std::vector<std::string> args = argv;
    std::vector<char*> cargs;
    for (auto& a : args) cargs.push_back(a.data());
    cargs.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    pid_t pid = 0;
    const int rc = posix_spawnp(&pid, args[0].c_str(), &actions, nullptr, cargs.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[1]);
    CommandOutput out;
    if (rc != 0) {
        close(fds[0]);
        out.exit_code = 127;
        out.output = args[0] + ": not found on PATH";
        return out;
    }
    char buf[4096];
    for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;) out.output.append(buf, n);
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    // posix_spawnp reports a missing program as the child's exit 127 on glibc.
    if (out.exit_code == 127 && out.output.empty()) out.output = args[0] + ": not found on PATH";
    return out;
}

std::string sbatch(const std::vector<std::string>& args) {
    std::vector<std::string> argv{"sbatch", "--parsable"};
    argv.insert(argv.end(), args.begin(), args.end());
    const CommandOutput r = runCommandCaptured(argv);
    std::string out = r.output;
    while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
    if (r.exit_code != 0) {
        throw DataError("sbatch failed (exit " + std::to_string(r.exit_code) + "): " + out +
                        (r.exit_code == 127 ? " (is this a Slurm submit host?)" : ""));
    }
    // --parsable prints "jobid" or "jobid;cluster", after any warnings.
    const std::string last = out.substr(out.find_last_of('\n') + 1);
    return last.substr(0, last.find(';'));
}

std::optional<std::map<std::string, std::string>> queuedJobs(std::string* error) {
    const CommandOutput r = runCommandCaptured({"squeue", "-h", "-r", "-o", "%i|%T"});
    if (r.exit_code != 0) {
        if (error) *error = "squeue failed (exit " + std::to_string(r.exit_code) + "): " + r.output;
        return std::nullopt;
    }
    std::map<std::string, std::string> jobs;
    std::istringstream in(r.output);
    for (std::string line; std::getline(in, line);) {
        const auto bar = line.find('|');
        if (bar != std::string::npos) jobs[line.substr(0, bar)] = line.substr(bar + 1);
    }
    return jobs;
}

}  // namespace lidarmesh
