// lidarmesh bench: the Google Benchmark suite of pipelines/bench/*.cpp, linked into the CLI.
// Arguments after `bench` go to Google Benchmark, e.g.
//   lidarmesh bench --benchmark_filter=RayCast --benchmark_repetitions=5
// `lidarmesh bench odometry [--config F --frames N ...]` runs the odometry stage benchmarks
// and then the whole pipeline over a simulated sequence (bench/odometry_sequence_bench.hpp).

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "bench/odometry_sequence_bench.hpp"
#include "cli/command.hpp"

namespace lidarmesh::cli {

namespace {

int runBenchmarks(std::vector<std::string> args) {
    std::vector<char*> argv;
    static std::string name = "lidarmesh bench";
    argv.push_back(name.data());
    for (auto& a : args) argv.push_back(a.data());
    int argc = static_cast<int>(argv.size());
    benchmark::Initialize(&argc, argv.data());
    if (benchmark::ReportUnrecognizedArguments(argc, argv.data())) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

// `bench odometry`: its own options, then the stage benchmarks and the sequence.
Action odometryAction(const std::vector<std::string>& args) {
    auto options = std::make_shared<bench::OdometrySequenceOptions>();
    CLI::App app(
        "lidarmesh bench odometry: the odometry stage benchmarks (Google Benchmark), "
        "then the pipeline over a simulated sequence: per-stage median and p95 ms, Hz, "
        "error against the ground truth",
        "lidarmesh bench odometry");
    app.add_option("-c,--config", options->config, "pipeline YAML")
        ->capture_default_str()
        ->check(CLI::ExistingFile);
    app.add_option("--world", options->world, "simulated world: city | rural | wall")
        ->capture_default_str();
    app.add_option("--sensor", options->sensor, "hdl64 | lidar | tof")->capture_default_str();
    app.add_option("-n,--frames", options->frames, "frames of the sequence")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--seed", options->seed, "simulation seed")->capture_default_str();
    auto repetitions = std::make_shared<int>(3);
    app.add_option("--repetitions", *repetitions, "repetitions of each stage benchmark (median)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    auto skip_stages = std::make_shared<bool>(false);
    app.add_flag("--no-stage-benchmarks", *skip_stages, "only the sequence");
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
        app.parse(reversed);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return [code] { return code == 0 ? 0 : 2; };
    }
    return [options, repetitions, skip_stages] {
        if (!*skip_stages) {
            const int code =
                runBenchmarks({"--benchmark_filter=BM_Odometry",
                               "--benchmark_repetitions=" + std::to_string(*repetitions),
                               "--benchmark_report_aggregates_only=true"});
            if (code != 0) return code;
        }
        return bench::runOdometrySequence(*options);
    };
}

}  // namespace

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
        if (!args->empty() && args->front() == "odometry") {
            action = odometryAction(std::vector<std::string>(args->begin() + 1, args->end()));
            return;
        }
        action = [args] { return runBenchmarks(*args); };
    });
}

}  // namespace lidarmesh::cli
