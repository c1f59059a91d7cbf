// lidarmesh experiment: every dataset x variant of an experiment YAML, and its tables.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/command.hpp"
#include "pipelines/experiment.hpp"

namespace lidarmesh::cli {

void addExperimentCommand(CLI::App& app, Action& action) {
    auto* cmd = app.add_subcommand(
        "experiment", "Run an experiment YAML (datasets x variants) and write its tables");
    auto o = std::make_shared<ExperimentOptions>();
    cmd->add_option("file", o->file, "experiment YAML (configs/experiments/*.yaml)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("-j,--workers", o->workers, "runs at the same time (separate processes)")
        ->capture_default_str()
        ->check(CLI::Range(1, 256));
    cmd->add_option("-o,--out", o->out_root, "results root; the experiment writes OUT/NAME/")
        ->capture_default_str();
    cmd->add_flag("--force", o->force, "rerun runs that already finished (and resimulate)");
    cmd->footer(
        "Writes OUT/NAME/<dataset>/<variant>/ (a `lidarmesh run` folder with pipeline.yaml, "
        "log.txt, map_metrics.json), OUT/NAME/data/<dataset>/ (simulated data) and "
        "OUT/NAME/summary.{md,csv,tex,json} (with `layout:` also table.{md,csv,tex}, with "
        "`curves:` curves/*.csv). Runs whose run.json exists are reused, so an "
        "interrupted experiment continues where it stopped.\n"
        "Exit codes: 0 ok, 2 usage or configuration error, 1 data or runtime error.");
    cmd->callback([&action, o] {
        action = [o] {
            o->executable = std::filesystem::read_symlink("/proc/self/exe").string();
            const ExperimentReport r = runExperiment(*o);
            std::printf("%zu runs done, %zu reused, in %.1f s; tables in %s/summary.md\n", r.ran,
                        r.reused, r.seconds, r.dir.c_str());
            return 0;
        };
    });
}

}  // namespace lidarmesh::cli
