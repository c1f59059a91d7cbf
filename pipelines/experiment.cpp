#include "pipelines/experiment.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/config_layers.hpp"
#include "core/error.hpp"
#include "eval/map_metrics.hpp"
#include "io/atomic_file.hpp"
#include "io/mesh_io.hpp"
#include "io/point_cloud_io.hpp"
#include "pipelines/experiment_config.hpp"
#include "pipelines/experiment_curves.hpp"
#include "pipelines/experiment_summary.hpp"
#include "pipelines/experiment_tables.hpp"
#include "pipelines/map_metrics_json.hpp"
#include "pipelines/odometry_pipeline.hpp"
#include "pipelines/pipeline_config.hpp"
#include "sim/simulate_sequence.hpp"

extern char** environ;

namespace lidarmesh {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

std::string emit(const YAML::Node& node) {
    YAML::Emitter e;
    e << node;
    return std::string(e.c_str()) + "\n";
}

std::string readText(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The base pipeline with the variant's overrides, checked by building the pipeline from it.
std::string resolveVariant(const ExperimentConfig& config, const ExperimentVariant& variant) {
    const ConfigNode base = loadLayered(variant.base, [](const ConfigNode&) {});
    const YAML::Node resolved = overlay(base.yaml(), variant.overrides);
    const std::string origin =
        config.file + " variant '" + variant.name + "' (overrides on " + variant.base + ")";
    const PipelineConfig pipeline = PipelineConfig::fromYaml(ConfigNode(resolved, origin, "", 1));
    const OdometryPipeline check(pipeline);
    return "# " + config.name + " / " + variant.name + ": " + variant.base +
           " with the overrides of " + config.file + "\n" + emit(resolved);
}

struct Dataset {
    std::string data, sequence, frames, ground_truth;
};

Dataset prepareDataset(const ExperimentDataset& d, const fs::path& exp_dir, bool force) {
    if (!d.simulated) return {d.kitti, d.sequence, d.frames, d.ground_truth};
    const fs::path dir = exp_dir / "data" / d.name;
    const std::string wanted = emit(d.simulation.toYaml());
    const fs::path stamp = dir / "experiment_simulation.yaml";
    Dataset out{
        dir.string(), "00", "",
        d.simulation.ground_truth.enabled ? (dir / "ground_truth.ply").string() : std::string()};
    if (fs::exists(stamp) && !force) {
        if (readText(stamp) != wanted) {
            throw ConfigError(dir.string() + " was simulated with other settings than dataset '" +
                              d.name +
                              "' now has: rerun with --force (reruns every run) or "
                              "give the dataset a new name");
        }
        return out;
    }
    // Simulated beside its final place and renamed there when complete.
    const fs::path partial = dir.string() + ".partial";
    fs::remove_all(partial);
    std::printf("simulating dataset '%s' (%d frames of %s)\n", d.name.c_str(), d.simulation.frames,
                d.simulation.world.c_str());
    std::fflush(stdout);
    sim::simulateSequence(d.simulation, partial.string());
    {
        AtomicFile f((partial / "experiment_simulation.yaml").string());
        f.stream() << wanted;
        f.commit();
    }
    fs::remove_all(dir);
    fs::rename(partial, dir);
    return out;
}

struct Run {
    std::size_t dataset = 0, variant = 0;
    fs::path dir;
    bool done = false;
    int exit_code = 0;
};

pid_t launch(const std::string& executable, const Run& run, const Dataset& data) {
    std::vector<std::string> args{
        executable, "run",           "-c", (run.dir / "pipeline.yaml").string(),
        "-d",       data.data,       "-s", data.sequence,
        "-o",       run.dir.string()};
    if (!data.frames.empty()) {
        args.push_back("-f");
        args.push_back(data.frames);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string log = (run.dir / "log.txt").string();
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, executable.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw DataError(executable + ": cannot start it for " + run.dir.string());
    return pid;
}

std::string lastLine(const fs::path& log) {
    std::ifstream in(log);
    std::string line, last;
    while (std::getline(in, line)) {
        if (!line.empty()) last = line;
    }
    return last;
}

// Column `name` of a CSV file: its mean (scaled) or its last / largest value.
enum class Reduce { Mean, Last, Max };
double csvColumn(const fs::path& file, const std::string& name, Reduce reduce) {
    std::ifstream in(file);
    std::string line;
    if (!std::getline(in, line)) return NAN;
    auto split = [](const std::string& s) {
        std::vector<std::string> out;
        std::stringstream ss(s);
        for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
        return out;
    };
    const auto header = split(line);
    std::size_t col = header.size();
    for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i] == name) col = i;
    }
    if (col == header.size()) return NAN;
    double sum = 0.0, last = NAN, max = NAN;
    std::size_t n = 0;
    while (std::getline(in, line)) {
        const auto f = split(line);
        if (col >= f.size()) continue;
        const double v = std::stod(f[col]);
        sum += v;
        last = v;
        max = std::isnan(max) ? v : std::max(max, v);
        ++n;
    }
    if (reduce == Reduce::Last) return last;
    if (reduce == Reduce::Max) return max;
    return n ? sum / n : NAN;
}

nlohmann::json readJson(const fs::path& file) {
    std::ifstream in(file);
    if (!in) return nlohmann::json::object();
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw DataError(file.string() + ": not valid JSON: " + e.what());
    }
}

void writeMapMetrics(const fs::path& run_dir, const std::string& ground_truth,
                     const MapMetricsConfig& config) {
    const std::vector<Eigen::Vector3d> gt = readPointCloud(ground_truth);
    MapMetrics m;
    std::string map_file;
    if (fs::exists(run_dir / "mesh.ply")) {
        map_file = "mesh.ply";
        m = evaluateMesh(readPly((run_dir / map_file).string()), gt, config);
    } else if (fs::exists(run_dir / "map.ply")) {
        map_file = "map.ply";
        m = evaluateMap(readPointCloud((run_dir / map_file).string()), gt, config);
    } else {
        return;  // the map is neither a mesh nor points
    }
    nlohmann::json j;
    j["map"] = map_file;
    j["ground_truth"] = ground_truth;
    j["config_yaml"] = emit(config.toYaml());
    j["metrics"] = mapMetricsJson(m);
    AtomicFile f((run_dir / "map_metrics.json").string());
    f.stream() << j.dump(2) << "\n";
    f.commit();
}

double metricOf(const MetricInfo& metric, const fs::path& dir, const nlohmann::json& run,
                const nlohmann::json& map) {
    auto number = [](const nlohmann::json& j, const std::string& key) {
        return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
    };
    const std::string& n = metric.name;
    if (metric.map_metric) return map.contains("metrics") ? number(map["metrics"], n) : NAN;
    if (n == "registration_ms")
        return 1e3 * csvColumn(dir / "timings.csv", "registration", Reduce::Mean);
    if (n == "frame_ms") return 1e3 * csvColumn(dir / "timings.csv", "total", Reduce::Mean);
    if (n == "map_bytes") return csvColumn(dir / "memory.csv", "map_bytes", Reduce::Last);
    if (n == "map_bytes_max") return csvColumn(dir / "memory.csv", "map_bytes", Reduce::Max);
    if (n == "mesh_bytes") return csvColumn(dir / "memory.csv", "global_mesh", Reduce::Last);
    if (n.compare(0, 5, "plane") == 0 || n.compare(0, 9, "raw_plane") == 0) {
        return csvColumn(dir / "map_stats.csv", n, Reduce::Last);
    }
    // The devkit's errors need a segment of at least 100 m; without one there is no value.
    if ((n == "kitti_t_err_percent" || n == "kitti_r_err_deg_per_100m") &&
        run.contains("metrics") && number(run["metrics"], "kitti_segments") == 0.0) {
        return NAN;
    }
    if (run.contains(n)) return number(run, n);
    return run.contains("metrics") ? number(run["metrics"], n) : NAN;
}

}  // namespace

ExperimentReport runExperiment(const ExperimentOptions& options) {
    const auto start = Clock::now();
    const ExperimentConfig config = ExperimentConfig::load(options.file);
    if (options.workers < 1) throw ConfigError("--workers: expected at least 1");
    if (options.executable.empty()) throw ConfigError("runExperiment: no lidarmesh executable");

    // Every variant checked before any work.
    std::vector<std::string> pipelines;
    for (const auto& v : config.variants) pipelines.push_back(resolveVariant(config, v));

    const fs::path exp_dir = fs::path(options.out_root) / config.name;
    fs::create_directories(exp_dir);
    std::vector<Dataset> data;
    for (const auto& d : config.datasets) data.push_back(prepareDataset(d, exp_dir, options.force));

    ExperimentReport report;
    report.dir = exp_dir.string();
    std::vector<Run> runs;
    for (std::size_t d = 0; d < config.datasets.size(); ++d) {
        for (std::size_t v = 0; v < config.variants.size(); ++v) {
            Run run{d, v, exp_dir / config.datasets[d].name / config.variants[v].name};
            run.done = fs::exists(run.dir / "run.json") && !options.force;
            if (run.done) {
                ++report.reused;
                if (readText(run.dir / "pipeline.yaml") != pipelines[v]) {
                    std::printf(
                        "warning: %s ran with another pipeline than the experiment now "
                        "gives (kept; --force reruns)\n",
                        run.dir.c_str());
                }
            }
            runs.push_back(run);
        }
    }

    // The runs, at most `workers` at a time.
    std::map<pid_t, std::size_t> running;
    std::size_t next = 0, finished = 0;
    const std::size_t todo = runs.size() - report.reused;
    std::map<std::size_t, Clock::time_point> started;
    auto startNext = [&] {
        while (next < runs.size() && runs[next].done) ++next;
        if (next == runs.size()) return false;
        Run& run = runs[next];
        fs::create_directories(run.dir);
        fs::remove(run.dir / "run.json");  // --force: the folder is no longer a finished run
        fs::remove(run.dir / "map_metrics.json");
        {
            AtomicFile f((run.dir / "pipeline.yaml").string());
            f.stream() << pipelines[run.variant];
            f.commit();
        }
        running[launch(options.executable, run, data[run.dataset])] = next;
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
        Run& run = runs[it->second];
        const double secs =
            std::chrono::duration<double>(Clock::now() - started[it->second]).count();
        running.erase(it);
        run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        run.done = run.exit_code == 0 && fs::exists(run.dir / "run.json");
        ++finished;
        if (run.done) {
            ++report.ran;
        } else {
            ++report.failed;
        }
        std::printf("[%zu/%zu] %s/%s %s in %.1f s\n", finished, todo,
                    config.datasets[run.dataset].name.c_str(),
                    config.variants[run.variant].name.c_str(), run.done ? "done" : "FAILED", secs);
        std::fflush(stdout);
        startNext();
    }

    // Map metrics of the finished runs (computed once, kept in the run folder).
    std::vector<SummaryRow> rows;
    std::vector<CurveRun> curve_runs;
    for (const Run& run : runs) {
        if (!run.done) continue;
        const std::string& gt = data[run.dataset].ground_truth;
        if (config.needsMapMetrics() && !gt.empty() && !fs::exists(run.dir / "map_metrics.json")) {
            writeMapMetrics(run.dir, gt, config.map_metrics);
        }
        const nlohmann::json info = readJson(run.dir / "run.json");
        const nlohmann::json map = readJson(run.dir / "map_metrics.json");
        SummaryRow row;
        row.dataset = config.datasets[run.dataset].name;
        row.variant = config.variants[run.variant].name;
        row.run_dir = fs::relative(run.dir, exp_dir).string();
        row.base = config.variants[run.variant].base;
        row.group = config.variants[run.variant].group;
        row.settings = config.variants[run.variant].settings;
        for (const auto& m : config.metrics) row.values.push_back(metricOf(m, run.dir, info, map));
        rows.push_back(row);
        curve_runs.push_back({row.dataset + "/" + row.variant, run.dir.string()});
    }
    writeSummaries(exp_dir.string(), config, rows);
    writeLayoutTables(exp_dir.string(), config, rows);
    writeCurves(exp_dir.string(), config, curve_runs);
    report.seconds = std::chrono::duration<double>(Clock::now() - start).count();

    if (report.failed > 0) {
        std::string message =
            std::to_string(report.failed) + " of " + std::to_string(runs.size()) + " runs failed:";
        bool config_error = false;
        for (const Run& run : runs) {
            if (run.done || run.exit_code == 0) continue;
            config_error = config_error || run.exit_code == 2;
            message += "\n  " + run.dir.string() + " (exit " + std::to_string(run.exit_code) +
                       "): " + lastLine(run.dir / "log.txt");
        }
        if (config_error) throw ConfigError(message);
        throw DataError(message);
    }
    return report;
}

}  // namespace lidarmesh
