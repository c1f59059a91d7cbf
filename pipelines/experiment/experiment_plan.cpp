#include "pipelines/experiment/experiment_plan.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/config_layers.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "pipelines/odometry/odometry_pipeline.hpp"
#include "pipelines/odometry/pipeline_config.hpp"
#include "sim/simulate_sequence.hpp"

namespace lidarmesh {

namespace fs = std::filesystem;

std::string emitYaml(const YAML::Node& node) {
    YAML::Emitter e;
    e << node;
    return std::string(e.c_str()) + "\n";
}

namespace {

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
           " with the overrides of " + config.file + "\n" + emitYaml(resolved);
}

RunData locateDataset(const ExperimentDataset& d, const fs::path& exp_dir) {
    if (!d.simulated) return {d.kitti, d.sequence, d.frames, d.ground_truth};
    const fs::path dir = exp_dir / "data" / d.name;
    return {
        dir.string(), "00", "",
        d.simulation.ground_truth.enabled ? (dir / "ground_truth.ply").string() : std::string()};
}

RunData prepareDataset(const ExperimentDataset& d, const fs::path& exp_dir, bool force) {
    const RunData out = locateDataset(d, exp_dir);
    if (!d.simulated) return out;
    const fs::path dir = exp_dir / "data" / d.name;
    const std::string wanted = emitYaml(d.simulation.toYaml());
    const fs::path stamp = dir / "experiment_simulation.yaml";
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

}  // namespace

std::string ExperimentRun::label(const ExperimentConfig& config) const {
    return config.datasets[dataset].name + "/" + config.variants[variant].name;
}

ExperimentPlan planExperiment(const std::string& file, const std::string& out_root, bool force,
                              PrepareData prepare) {
    ExperimentPlan plan;
    plan.config = ExperimentConfig::load(file);
    const ExperimentConfig& config = plan.config;

    // Every variant checked before any work.
    for (const auto& v : config.variants) plan.pipelines.push_back(resolveVariant(config, v));

    plan.dir = fs::path(out_root) / config.name;
    if (prepare == PrepareData::Simulate) fs::create_directories(plan.dir);
    for (const auto& d : config.datasets) {
        plan.data.push_back(prepare == PrepareData::Simulate ? prepareDataset(d, plan.dir, force)
                                                             : locateDataset(d, plan.dir));
    }

    for (std::size_t d = 0; d < config.datasets.size(); ++d) {
        for (std::size_t v = 0; v < config.variants.size(); ++v) {
            ExperimentRun run;
            run.index = plan.runs.size();
            run.dataset = d;
            run.variant = v;
            run.dir = plan.dir / config.datasets[d].name / config.variants[v].name;
            run.done = fs::exists(run.dir / "run.json") && !force;
            run.resume = !run.done && !force && fs::exists(run.dir / "checkpoint" / "state.bin");
            if (run.done && readText(run.dir / "pipeline.yaml") != plan.pipelines[v]) {
                std::printf(
                    "warning: %s ran with another pipeline than the experiment now "
                    "gives (kept; --force reruns)\n",
                    run.dir.c_str());
            }
            plan.runs.push_back(run);
        }
    }
    return plan;
}

void prepareRunFolder(const ExperimentPlan& plan, const ExperimentRun& run) {
    fs::create_directories(run.dir);
    fs::remove(run.dir / "run.json");  // --force: the folder is no longer a finished run
    fs::remove(run.dir / "map_metrics.json");
    AtomicFile f((run.dir / "pipeline.yaml").string());
    f.stream() << plan.pipelines[run.variant];
    f.commit();
}

std::vector<std::string> runCommand(const std::string& executable, const ExperimentPlan& plan,
                                    const ExperimentRun& run) {
    const RunData& data = plan.data[run.dataset];
    std::vector<std::string> args{
        executable, "run",           "-c", (run.dir / "pipeline.yaml").string(),
        "-d",       data.data,       "-s", data.sequence,
        "-o",       run.dir.string()};
    if (!data.frames.empty()) {
        args.push_back("-f");
        args.push_back(data.frames);
    }
    if (plan.config.checkpoint_every > 0) {
        args.push_back("--checkpoint-every");
        args.push_back(std::to_string(plan.config.checkpoint_every));
    }
    if (run.resume) args.push_back("--resume");
    return args;
}

}  // namespace lidarmesh
