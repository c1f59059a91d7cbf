// lidarmesh bench: the Google Benchmark suite of pipelines/bench/*.cpp, linked into the CLI.
// Arguments after `bench` go to Google Benchmark, e.g.
//   lidarmesh bench --benchmark_filter=RayCast --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "cli/command.hpp"

namespace lidarmesh::cli {

void addBenchCommand(CLI::App& app, Action& action) {
    auto* cmd = app.add_subcommand(
        "bench", "Run the benchmarks (Google Benchmark; pass --benchmark_* flags through)");
    cmd->allow_extras();
    cmd->prefix_command();
    cmd->footer(
        "Examples: lidarmesh bench --benchmark_filter=Registration "
        "--benchmark_repetitions=5 --benchmark_report_aggregates_only=true");
    cmd->callback([&action, cmd] {
        auto args = std::make_shared<std::vector<std::string>>(cmd->remaining());
        action = [args] {
            std::vector<char*> argv;
            static std::string name = "lidarmesh bench";
            argv.push_back(name.data());
            for (auto& a : *args) argv.push_back(a.data());
            int argc = static_cast<int>(argv.size());
            benchmark::Initialize(&argc, argv.data());
            if (benchmark::ReportUnrecognizedArguments(argc, argv.data())) return 2;
            benchmark::RunSpecifiedBenchmarks();
            benchmark::Shutdown();
            return 0;
        };
    });
}

}  // namespace lidarmesh::cli
