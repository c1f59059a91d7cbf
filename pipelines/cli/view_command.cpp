// lidarmesh view RUN_OR_EXPERIMENT_DIR [--port 8080] [--bind 127.0.0.1]: a browser viewer of a
// run (finished, or in progress: it follows the run's *.partial files and live_mesh.ply) or of
// an experiment's runs, served on this machine only unless --bind says otherwise
// (pipelines/view/README.md).

#include <cstdio>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "core/error.hpp"
#include "pipelines/view/view_server.hpp"

namespace lidarmesh::cli {

namespace {

struct ViewCommandOptions {
    std::string folder;
    view::ViewOptions server;
};

int runView(const ViewCommandOptions& o) {
    view::ViewFolder folder = view::discoverViewFolder(o.folder);
    const auto web = view::findWebFolder();
    if (web.empty()) {
        throw DataError(
            "view: the page's files (index.html) are neither in PREFIX/share/lidarmesh/view nor "
            "in the source tree's pipelines/view/web; reinstall (cmake --install)");
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(web / "node_modules/three/build/three.module.js", ec)) {
        throw DataError("view: three.js is missing from " + (web / "node_modules/three").string() +
                        "; run scripts/install_deps.sh (npm ci in pipelines/view/web)");
    }
    const std::string what = folder.kind == view::FolderKind::Run
                                 ? std::string("run")
                                 : "experiment, " + std::to_string(folder.runs.size()) + " runs";
    const std::string name = folder.root.string();
    view::ViewServer server(std::move(folder), web, o.server);
    server.run([&](const std::string& url) {
        std::printf("lidarmesh view: %s (%s) at %s (Ctrl-C to stop)\n", name.c_str(), what.c_str(),
                    url.c_str());
        std::fflush(stdout);
    });
    return 0;
}

}  // namespace

void addViewCommand(CLI::App& app, Action& action) {
    auto* cmd = app.add_subcommand(
        "view", "Serve a browser viewer of a run (finished or in progress) or an experiment");
    auto o = std::make_shared<ViewCommandOptions>();
    cmd->add_option("folder", o->folder, "a run folder (lidarmesh run -o) or an experiment folder")
        ->required();
    cmd->add_option("-p,--port", o->server.port, "TCP port (0: any free one, printed)")
        ->check(CLI::Range(0, 65535))
        ->capture_default_str();
    cmd->add_option("--bind", o->server.bind,
                    "address to listen on (127.0.0.1: this machine only; 0.0.0.0: every network)")
        ->capture_default_str();
    cmd->add_option("--data", o->server.data,
                    "the data of a run in progress (run.json names it only at the end): "
                    "ground-truth colours, trajectory and scans while it goes")
        ->check(CLI::ExistingPath);
    cmd->add_option("--sequence", o->server.sequence, "the KITTI sequence of --data, e.g. 00");
    cmd->add_option("--max-error", o->server.mesh.max_error,
                    "decimation bound of the mesh sent to the browser [m] (0: weld only)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->callback([&action, o] { action = [o] { return runView(*o); }; });
}

}  // namespace lidarmesh::cli
