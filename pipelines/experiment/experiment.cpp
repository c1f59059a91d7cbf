#include "pipelines/experiment/experiment.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "core/error.hpp"
#include "pipelines/experiment/experiment_plan.hpp"
#include "pipelines/experiment/experiment_results.hpp"

extern char** environ;

namespace lidarmesh {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

pid_t launch(const std::string& executable, const ExperimentPlan& plan, const ExperimentRun& run) {
    std::vector<std::string> args = runCommand(executable, plan, run);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string log = (run.dir / "log.txt").string();
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    // The run dies with this process (see cli/run_command.cpp): an experiment killed with
    // kill -9 leaves no run behind to race its restart.
    std::vector<std::string> env_strings{"LIDARMESH_PARENT_PID=" + std::to_string(getpid())};
    for (char** e = environ; *e != nullptr; ++e) {
        if (std::string(*e).rfind("LIDARMESH_PARENT_PID=", 0) != 0) env_strings.push_back(*e);
    }
    std::vector<char*> envp;
    for (auto& e : env_strings) envp.push_back(e.data());
    envp.push_back(nullptr);
    pid_t pid = 0;
    const int rc =
        posix_spawn(&pid, executable.c_str(), &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw DataError(executable + ": cannot start it for " + run.dir.string());
    return pid;
}

}  // namespace

ExperimentReport runExperiment(const ExperimentOptions& options) {
    const auto start = Clock::now();
    if (options.workers < 1) throw ConfigError("--workers: expected at least 1");
    if (options.executable.empty()) throw ConfigError("runExperiment: no lidarmesh executable");
    ExperimentPlan plan = planExperiment(options.file, options.out_root, options.force);
    const ExperimentConfig& config = plan.config;
    std::vector<ExperimentRun>& runs = plan.runs;

    ExperimentReport report;
    report.dir = plan.dir.string();
    std::vector<int> exit_codes(runs.size(), 0);
    for (const ExperimentRun& run : runs) report.reused += run.done ? 1 : 0;

    // The runs, at most `workers` at a time.
    std::map<pid_t, std::size_t> running;
    std::size_t next = 0, finished = 0;
    const std::size_t todo = runs.size() - report.reused;
    std::map<std::size_t, Clock::time_point> started;
    auto startNext = [&] {
        while (next < runs.size() && runs[next].done) ++next;
        if (next == runs.size()) return false;
        const ExperimentRun& run = runs[next];
        prepareRunFolder(plan, run);
        running[launch(options.executable, plan, run)] = next;
        started[next] = Clock::now();
        ++next;
        return true;
    };
    while (running.size() < static_cast<std::size_t>(options.workers) && startNext()) {
    }
    while (!running.empty()) {
        int status = 0;
        const pid_t pid = waitpid(-1, &status, 0);
        if (pid < 0) break;
        const auto it = running.find(pid);
        if (it == running.end()) continue;
        ExperimentRun& run = runs[it->second];
        const double secs =
            std::chrono::duration<double>(Clock::now() - started[it->second]).count();
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        exit_codes[it->second] = code;
        running.erase(it);
        run.done = code == 0 && fs::exists(run.dir / "run.json");
        ++finished;
        if (run.done) {
            ++report.ran;
        } else {
            ++report.failed;
        }
        std::printf("[%zu/%zu] %s %s in %.1f s\n", finished, todo, run.label(config).c_str(),
                    run.done ? "done" : "FAILED", secs);
        std::fflush(stdout);
        startNext();
    }

    writeExperimentTables(plan);
    report.seconds = std::chrono::duration<double>(Clock::now() - start).count();

    if (report.failed > 0) {
        std::string message =
            std::to_string(report.failed) + " of " + std::to_string(runs.size()) + " runs failed:";
        bool config_error = false;
        for (const ExperimentRun& run : runs) {
            const int code = exit_codes[run.index];
            if (run.done || code == 0) continue;
            config_error = config_error || code == 2;
            message += "\n  " + run.dir.string() + " (exit " + std::to_string(code) +
                       "): " + lastLogLine(run.dir / "log.txt");
        }
        if (config_error) throw ConfigError(message);
        throw DataError(message);
    }
    return report;
}

}  // namespace lidarmesh
