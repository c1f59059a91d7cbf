#include "pipelines/experiment/experiment_results.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "eval/map_metrics.hpp"
#include "io/atomic_file.hpp"
#include "io/mesh_io.hpp"
#include "io/point_cloud_io.hpp"
#include "pipelines/experiment/experiment_curves.hpp"
#include "pipelines/experiment/experiment_summary.hpp"
#include "pipelines/experiment/experiment_tables.hpp"
#include "pipelines/evaluation/map_metrics_json.hpp"
#include "pipelines/evaluation/scan_map_consistency.hpp"

namespace lidarmesh {

namespace fs = std::filesystem;

namespace {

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
    j["config_yaml"] = emitYaml(config.toYaml());
    j["metrics"] = mapMetricsJson(m);
    AtomicFile f((run_dir / "map_metrics.json").string());
    f.stream() << j.dump(2) << "\n";
    f.commit();
}

// consistency.json: the map consistency of the run's own poses on its scans, computed once.
void writeConsistency(const fs::path& run_dir, const ConsistencyConfig& config) {
    const nlohmann::json run = readJson(run_dir / "run.json");
    ScanMapConsistencyOptions o;
    o.data = run.value("data_path", "");
    o.sequence = run.value("sequence", "");
    o.poses = (run_dir / "poses.txt").string();
    if (run.contains("frames") && run["frames"].size() == 2) {
        o.frames.first = run["frames"][0].get<std::size_t>();
        o.frames.end = run["frames"][1].get<std::size_t>();
    }
    o.config = config;
    const ConsistencyMetrics m = evaluateScanMapConsistency(o);
    nlohmann::json j;
    j["config_yaml"] = emitYaml(config.toYaml());
    j["mean_map_entropy"] = m.mean_map_entropy;
    j["mean_plane_variance_m2"] = m.mean_plane_variance;
    j["evaluated_points"] = m.evaluated_points;
    j["map_points"] = m.map_points;
    AtomicFile f((run_dir / "consistency.json").string());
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
    if (n == "mean_map_entropy" || n == "mean_plane_variance_m2") {
        return number(readJson(dir / "consistency.json"), n);
    }
    if (n == "registration_ms")
        return 1e3 * csvColumn(dir / "timings.csv", "registration", Reduce::Mean);
    if (n == "frame_ms") return 1e3 * csvColumn(dir / "timings.csv", "total", Reduce::Mean);
    if (n == "map_bytes") return csvColumn(dir / "memory.csv", "map_bytes", Reduce::Last);
    if (n == "map_bytes_max") return csvColumn(dir / "memory.csv", "map_bytes", Reduce::Max);
    if (n == "mesh_bytes") return csvColumn(dir / "memory.csv", "global_mesh", Reduce::Last);
    if (n == "global_mesh_bytes" || n == "global_mesh_mb_per_km") {
        const nlohmann::json& after =
            run.contains("map_after_finish") ? run["map_after_finish"] : nlohmann::json();
        const double bytes =
            after.contains("statistics") ? number(after["statistics"], "global_mesh_bytes") : NAN;
        if (n == "global_mesh_bytes") return bytes;
        // Per km of the ground truth's path (runs without ground truth have none).
        const double km =
            run.contains("metrics") ? 1e-3 * number(run["metrics"], "path_length_m") : NAN;
        return km > 0.0 ? 1e-6 * bytes / km : NAN;
    }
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

std::string lastLogLine(const fs::path& log) {
    std::ifstream in(log);
    std::string line, last;
    while (std::getline(in, line)) {
        if (!line.empty()) last = line;
    }
    return last;
}

std::size_t writeExperimentTables(const ExperimentPlan& plan) {
    const ExperimentConfig& config = plan.config;
    std::vector<SummaryRow> rows;
    std::vector<CurveRun> curve_runs;
    for (const ExperimentRun& run : plan.runs) {
        if (!fs::exists(run.dir / "run.json")) continue;
        const std::string& gt = plan.data[run.dataset].ground_truth;
        if (config.needsMapMetrics() && !gt.empty() && !fs::exists(run.dir / "map_metrics.json")) {
            writeMapMetrics(run.dir, gt, config.map_metrics);
        }
        if (config.needsConsistency() && !fs::exists(run.dir / "consistency.json")) {
            writeConsistency(run.dir, config.consistency);
        }
        const nlohmann::json info = readJson(run.dir / "run.json");
        const nlohmann::json map = readJson(run.dir / "map_metrics.json");
        SummaryRow row;
        row.dataset = config.datasets[run.dataset].name;
        row.variant = config.variants[run.variant].name;
        row.run_dir = fs::relative(run.dir, plan.dir).string();
        row.base = config.variants[run.variant].base;
        row.group = config.variants[run.variant].group;
        row.settings = config.variants[run.variant].settings;
        for (const auto& m : config.metrics) row.values.push_back(metricOf(m, run.dir, info, map));
        rows.push_back(row);
        curve_runs.push_back({run.label(config), run.dir.string()});
    }
    fs::create_directories(plan.dir);
    writeSummaries(plan.dir.string(), config, rows);
    writeLayoutTables(plan.dir.string(), config, rows);
    writeCurves(plan.dir.string(), config, curve_runs);
    return rows.size();
}

}  // namespace lidarmesh
