#include "pipelines/experiment/experiment_config.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "core/error.hpp"
#include "pipelines/odometry/run_sequence.hpp"

namespace lidarmesh {

namespace fs = std::filesystem;

const std::vector<MetricInfo>& knownMetrics() {
    static const std::vector<MetricInfo> metrics{
        // run.json "metrics" (when the data has ground-truth poses)
        {"kitti_t_err_percent", -1, false},
        {"kitti_r_err_deg_per_100m", -1, false},
        {"kitti_segments", 0, false},
        {"ate_rmse_m", -1, false},
        {"rpe_t_mean_m", -1, false},
        {"rpe_r_mean_deg", -1, false},
        {"rpe_t_max_m", -1, false},
        {"rpe_r_max_deg", -1, false},
        {"path_length_m", 0, false},
        // run.json
        {"mean_hz", +1, false},
        {"wall_time_s", -1, false},
        {"lost_frames", -1, false},
        {"num_frames", 0, false},
        // timings.csv (mean per frame) and memory.csv (after the last frame / the peak)
        {"registration_ms", -1, false},
        {"frame_ms", -1, false},
        {"map_bytes", -1, false},
        {"map_bytes_max", -1, false},
        {"mesh_bytes", -1, false},  // memory.csv global_mesh: a mesh map's mesh in memory
        // run.json: the whole global mesh once the run is over (compact, in memory and
        // spilled), per km of path, and the process's peak resident set
        {"global_mesh_bytes", -1, false},
        {"global_mesh_mb_per_km", -1, false},
        {"peak_rss_bytes", -1, false},
        // map_stats.csv after the last frame: the PPM's plane fit (the PPM paper's wall)
        {"plane_rms_m", -1, false},
        {"plane_correlation", +1, false},
        {"raw_plane_rms_m", -1, false},
        {"raw_plane_correlation", +1, false},
        // map_metrics.json (eval/map_metrics.hpp against the dataset's ground-truth cloud)
        {"accuracy_m", -1, true},
        {"completeness_m", -1, true},
        {"chamfer_l1_m", -1, true},
        {"chamfer_l2_m", -1, true},
        {"precision_percent", +1, true},
        {"recall_percent", +1, true},
        {"fscore_percent", +1, true},
        {"far_percent", -1, true},
        {"doubled_surface_percent", -1, true},
        // consistency.json (eval/map_consistency.hpp: no ground truth needed)
        {"mean_map_entropy", -1, false},
        {"mean_plane_variance_m2", -1, false},
    };
    return metrics;
}

bool ExperimentConfig::needsConsistency() const {
    return std::any_of(metrics.begin(), metrics.end(), [](const MetricInfo& m) {
        return m.name == "mean_map_entropy" || m.name == "mean_plane_variance_m2";
    });
}

bool ExperimentConfig::needsMapMetrics() const {
    return std::any_of(metrics.begin(), metrics.end(),
                       [](const MetricInfo& m) { return m.map_metric; });
}

void setDotted(YAML::Node& tree, const std::string& dotted_key, const YAML::Node& value) {
    const auto dot = dotted_key.find('.');
    if (dot == std::string::npos) {
        tree[dotted_key] = YAML::Clone(value);
        return;
    }
    YAML::Node child = tree[dotted_key.substr(0, dot)];
    if (!child.IsMap()) child = YAML::Node(YAML::NodeType::Map);
    setDotted(child, dotted_key.substr(dot + 1), value);
    tree[dotted_key.substr(0, dot)] = child;
}

namespace {

void checkKeys(const ConfigNode& node, const std::set<std::string>& allowed) {
    if (!node.isMap()) node.fail("expected a map");
    for (auto it = node.yaml().begin(); it != node.yaml().end(); ++it) {
        const std::string key = it->first.Scalar();
        if (allowed.count(key)) continue;
        std::string valid;
        for (const auto& a : allowed) valid += (valid.empty() ? "" : ", ") + a;
        node[key].fail("unknown key '" + key + "' (valid: " + valid + ")");
    }
}

// The i-th element of a list (ConfigNode's operator[] is for maps).
ConfigNode element(const ConfigNode& list, std::size_t i) {
    const YAML::Node& view = list.yaml();
    const YAML::Node item = view[i];
    const int line = item.Mark().line >= 0 ? item.Mark().line + 1 : list.line();
    return ConfigNode(item, list.file(), list.path() + "[" + std::to_string(i) + "]", line);
}

std::string scalar(const ConfigNode& node) {
    if (!node.defined() || !node.yaml().IsScalar()) node.fail("expected a value");
    return node.yaml().Scalar();
}

// Names become folder names and table rows; a file system takes 255 bytes a name.
constexpr std::size_t kMaxName = 100;
std::string checkedName(const ConfigNode& node, std::set<std::string>& seen) {
    const std::string name = scalar(node);
    const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
    if (!ok || name == "data" || name[0] == '.' || name.size() > kMaxName) {
        node.fail("'" + name.substr(0, kMaxName) +
                  "': a name is at most 100 letters, digits, '_', '-', '.' (and not 'data')");
    }
    if (!seen.insert(name).second) node.fail("'" + name + "' is used twice");
    return name;
}

// fs::exists without its filesystem_error: a path the file system refuses (a name too long)
// gives `error` and false.
bool pathExists(const std::string& path, std::string& error) {
    std::error_code ec;
    const bool exists = fs::exists(path, ec);
    error = ec ? ec.message() : "";
    return exists;
}

std::string relativeTo(const std::string& file, const std::string& path) {
    const fs::path p(path);
    return (p.is_absolute() ? p : fs::path(file).parent_path() / p).lexically_normal().string();
}

ExperimentDataset readDataset(const ConfigNode& node, const std::string& file,
                              std::set<std::string>& seen) {
    checkKeys(node, {"name", "simulate", "kitti", "sequence", "frames", "ground_truth"});
    ExperimentDataset d;
    d.name = checkedName(node["name"], seen);
    const bool sim = node["simulate"].defined(), kitti = node["kitti"].defined();
    if (sim == kitti) node.fail("dataset '" + d.name + "': give exactly one of simulate, kitti");
    if (sim) {
        for (const char* k : {"sequence", "frames", "ground_truth"}) {
            if (node[k].defined()) {
                node[k].fail(std::string("'") + k +
                             "' is for kitti datasets (a simulated "
                             "sequence is all frames of sequence 00)");
            }
        }
        d.simulated = true;
        d.simulation = sim::SimulationConfig::fromYaml(node["simulate"]);
        return d;
    }
    d.kitti = relativeTo(file, scalar(node["kitti"]));
    d.kitti_where = node["kitti"].where();
    if (node["sequence"].defined()) d.sequence = scalar(node["sequence"]);
    if (node["frames"].defined()) {
        d.frames = scalar(node["frames"]);
        try {
            FrameRange::parse(d.frames);
        } catch (const ConfigError& e) {
            node["frames"].fail(e.what());
        }
    }
    if (node["ground_truth"].defined()) {
        d.ground_truth = relativeTo(file, scalar(node["ground_truth"]));
        d.ground_truth_where = node["ground_truth"].where();
    }
    return d;
}

std::string valueText(const YAML::Node& v) {
    if (v.IsScalar()) return v.Scalar();
    YAML::Emitter e;
    e << YAML::Flow << v;
    return e.c_str();
}

std::vector<std::pair<std::string, YAML::Node>> readOverrides(const ConfigNode& node) {
    if (!node.isMap()) node.fail("expected a map of dotted keys to values");
    std::vector<std::pair<std::string, YAML::Node>> out;
    for (auto it = node.yaml().begin(); it != node.yaml().end(); ++it) {
        const std::string key = it->first.Scalar();
        if (key.empty() || key.front() == '.' || key.back() == '.' || key == "base") {
            node[key].fail("'" + key + "' is not a pipeline key");
        }
        out.emplace_back(key, it->second);
    }
    return out;
}

ExperimentVariant makeVariant(std::string name, std::string base, std::string group,
                              const std::vector<std::pair<std::string, YAML::Node>>& settings) {
    ExperimentVariant v;
    v.name = std::move(name);
    v.base = std::move(base);
    v.group = std::move(group);
    v.overrides = YAML::Node(YAML::NodeType::Map);
    for (const auto& [key, value] : settings) {
        setDotted(v.overrides, key, value);
        v.settings.emplace_back(key, valueText(value));
    }
    return v;
}

std::string sanitized(std::string s) {
    for (char& c : s) {
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.')
            c = '_';
    }
    return s;
}

const std::vector<std::string> kTableDimensions{"variant", "dataset", "metric"};

TableLayout readLayout(const ConfigNode& node) {
    checkKeys(node, {"rows", "columns"});
    TableLayout layout;
    auto dimension = [&](const char* key) {
        const std::string d = scalar(node[key]);
        if (std::find(kTableDimensions.begin(), kTableDimensions.end(), d) ==
            kTableDimensions.end()) {
            node[key].fail("'" + d + "': expected variant, dataset or metric");
        }
        return d;
    };
    layout.rows = dimension("rows");
    layout.columns = dimension("columns");
    if (layout.rows == layout.columns) {
        node["columns"].fail("rows and columns are both '" + layout.rows +
                             "'; the third of variant, dataset, metric makes one table each");
    }
    return layout;
}

CurveSpec readCurve(const ConfigNode& node, std::set<std::string>& seen) {
    static const std::set<std::string> files{"memory", "timings", "map_stats"};
    const std::string name = scalar(node);
    const auto dot = name.find('.');
    const std::string stem = name.substr(0, dot);
    if (dot == std::string::npos || dot + 1 == name.size() || !files.count(stem)) {
        node.fail("'" + name +
                  "': expected FILE.COLUMN with FILE memory, timings or map_stats (the run "
                  "folder's CSV files), e.g. memory.map_bytes");
    }
    if (!seen.insert(name).second) node.fail("'" + name + "' is listed twice");
    return {name, stem + ".csv", name.substr(dot + 1)};
}

}  // namespace

std::string TableLayout::tables() const {
    for (const auto& d : kTableDimensions) {
        if (d != rows && d != columns) return d;
    }
    return "";
}

namespace {
// checkpoint: {every: K} - `lidarmesh run --checkpoint-every K` for every run.
struct CheckpointSettings : Config<CheckpointSettings> {
    int every = 0;
    template <class V>
    void fields(V& v) {
        v("every", every, "each run writes a checkpoint every K frames, 0 = none");
    }
    void validate(const ConfigNode& node) const {
        require(every >= 0, node, "every", ">= 0 (0: no checkpoints)", every);
    }
};
}  // namespace

ExperimentConfig ExperimentConfig::load(const std::string& file) {
    const ConfigNode root = ConfigNode::load(file);
    checkKeys(root, {"description", "datasets", "base", "variants", "grid", "metrics",
                     "map_metrics", "consistency", "layout", "curves", "slurm", "checkpoint"});
    ExperimentConfig c;
    c.file = file;
    c.name = fs::path(file).stem().string();

    const ConfigNode datasets = root["datasets"];
    if (!datasets.defined() || !datasets.yaml().IsSequence() || datasets.yaml().size() == 0) {
        datasets.fail("expected a list of datasets");
    }
    std::set<std::string> names;
    for (std::size_t i = 0; i < datasets.yaml().size(); ++i) {
        c.datasets.push_back(readDataset(element(datasets, i), file, names));
    }

    auto basePipeline = [&](const ConfigNode& node) {
        const std::string path = relativeTo(file, scalar(node));
        std::string error;
        if (!pathExists(path, error)) {
            node.fail("base pipeline '" + path + "' " +
                      (error.empty() ? "does not exist" : "cannot be read: " + error));
        }
        return path;
    };
    if (root["base"].defined()) c.base = basePipeline(root["base"]);

    // Named variants (or one without overrides), then each combined with every grid point.
    struct Named {
        std::string name, base, group;
        std::vector<std::pair<std::string, YAML::Node>> settings;
    };
    std::vector<Named> named;
    const ConfigNode variants = root["variants"];
    if (variants.defined()) {
        if (!variants.yaml().IsSequence()) {
            variants.fail("expected a list of {name, base, overrides}");
        }
        std::set<std::string> seen;
        for (std::size_t i = 0; i < variants.yaml().size(); ++i) {
            const ConfigNode v = element(variants, i);
            checkKeys(v, {"name", "base", "group", "overrides"});
            Named n;
            n.name = checkedName(v["name"], seen);
            if (v["base"].defined()) {
                n.base = basePipeline(v["base"]);
            } else if (c.base.empty()) {
                v.fail("variant '" + n.name +
                       "' has no base pipeline: give it `base: FILE`, or give the experiment one");
            } else {
                n.base = c.base;
            }
            if (v["group"].defined()) n.group = scalar(v["group"]);
            if (v["overrides"].defined()) n.settings = readOverrides(v["overrides"]);
            named.push_back(std::move(n));
        }
    }
    std::vector<std::pair<std::string, std::vector<std::pair<std::string, YAML::Node>>>> grid{
        {"", {}}};
    const ConfigNode g = root["grid"];
    if (g.defined()) {
        for (const auto& [key, values] : readOverrides(g)) {
            if (!values.IsSequence() || values.size() == 0) {
                g[key].fail("expected a list of values for '" + key + "'");
            }
            decltype(grid) next;
            for (const auto& [name, settings] : grid) {
                for (const auto& value : values) {
                    auto s = settings;
                    s.emplace_back(key, value);
                    const std::string part = sanitized(valueText(value));
                    next.emplace_back(name.empty() ? part : name + "-" + part, s);
                }
            }
            grid = std::move(next);
        }
    }
    if (named.empty()) {
        if (c.base.empty()) root["base"].fail("expected the base pipeline (a YAML file)");
        named.push_back({"", c.base, "", {}});
    }
    std::set<std::string> seen;
    for (const Named& n : named) {
        for (const auto& [gname, gsettings] : grid) {
            std::string name = n.name.empty()  ? gname
                               : gname.empty() ? n.name
                                               : n.name + "-" + gname;
            if (name.empty()) name = "base";
            if (name.size() > 2 * kMaxName) {
                root["grid"].fail("variant '" + name.substr(0, 40) + "...' has a name of " +
                                  std::to_string(name.size()) +
                                  " characters (it names a folder); at most " +
                                  std::to_string(2 * kMaxName) +
                                  ": shorten the grid values or name the variants");
            }
            if (!seen.insert(name).second) {
                root["grid"].fail("two variants are both named '" + name + "'");
            }
            auto settings = n.settings;
            settings.insert(settings.end(), gsettings.begin(), gsettings.end());
            c.variants.push_back(makeVariant(name, n.base, n.group, settings));
        }
    }

    const ConfigNode metrics = root["metrics"];
    if (!metrics.defined() || !metrics.yaml().IsSequence() || metrics.yaml().size() == 0) {
        metrics.fail("expected a list of metric names");
    }
    for (std::size_t i = 0; i < metrics.yaml().size(); ++i) {
        const ConfigNode m = element(metrics, i);
        const std::string name = scalar(m);
        const auto& known = knownMetrics();
        const auto it = std::find_if(known.begin(), known.end(),
                                     [&](const MetricInfo& k) { return k.name == name; });
        if (it == known.end()) {
            std::string valid;
            for (const auto& k : known) valid += (valid.empty() ? "" : ", ") + k.name;
            m.fail("unknown metric '" + name + "' (valid: " + valid + ")");
        }
        c.metrics.push_back(*it);
    }
    if (root["consistency"].defined()) {
        c.consistency = ConsistencyConfig::fromYaml(root["consistency"]);
    }
    if (root["map_metrics"].defined()) {
        c.map_metrics = MapMetricsConfig::fromYaml(root["map_metrics"]);
    }
    if (root["slurm"].defined()) c.slurm = SlurmSettings::fromYaml(root["slurm"]);
    if (root["checkpoint"].defined()) {
        c.checkpoint_every = CheckpointSettings::fromYaml(root["checkpoint"]).every;
    }
    if (root["layout"].defined()) c.layout = readLayout(root["layout"]);
    const ConfigNode curves = root["curves"];
    if (curves.defined()) {
        if (!curves.yaml().IsSequence()) curves.fail("expected a list such as [memory.map_bytes]");
        std::set<std::string> seen;
        for (std::size_t i = 0; i < curves.yaml().size(); ++i) {
            c.curves.push_back(readCurve(element(curves, i), seen));
        }
    }
    // Missing data only after the whole file is known to be well-formed.
    for (const auto& d : c.datasets) {
        std::string error;
        if (!d.simulated && !pathExists(d.kitti, error)) {
            throw DataError(d.kitti_where + ": dataset '" + d.name + "': '" + d.kitti + "' " +
                            (error.empty() ? "does not exist" : "cannot be read: " + error));
        }
        if (!d.ground_truth.empty() && !pathExists(d.ground_truth, error)) {
            throw DataError(d.ground_truth_where + ": dataset '" + d.name + "': '" +
                            d.ground_truth + "' " +
                            (error.empty() ? "does not exist" : "cannot be read: " + error));
        }
    }
    return c;
}

}  // namespace lidarmesh
