// lidarmesh: LiDAR odometry and mesh mapping. See README.md.

#include <malloc.h>

#include <csignal>
#include <filesystem>
#include <iostream>

#include "cli/command.hpp"
#include "core/error.hpp"
#include "core/version.hpp"
#include "pipelines/stages/plugins.hpp"

namespace {
std::string g_invocation;

// An installed lidarmesh (PREFIX/bin/lidarmesh) loads the plugins of PREFIX/lib/lidarmesh/plugins.
void addInstalledPluginDirectory() {
    std::error_code ec;
    const auto exe = std::filesystem::canonical("/proc/self/exe", ec);
    if (ec) return;
    lidarmesh::addPluginDirectory(
        (exe.parent_path().parent_path() / LIDARMESH_PLUGIN_INSTALL_DIR).string());
}
}  // namespace

const std::string& lidarmesh::cli::invocation() { return g_invocation; }

int main(int argc, char** argv) {
    using namespace lidarmesh;
    // Fresh pages cost about 7 us each on these VMs: keep freed memory in the heap for reuse
    // instead of returning large blocks to the kernel after every scan.
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    // A file over the size limit (`ulimit -f`) would kill the process by SIGXFSZ, with no
    // message and a temporary file left behind; ignored, the write fails with EFBIG instead
    // and becomes the usual one-line error naming the file.
    std::signal(SIGXFSZ, SIG_IGN);
    for (int i = 0; i < argc; ++i) g_invocation += (i ? " " : "") + std::string(argv[i]);
    CLI::App app{"lidarmesh: modular LiDAR odometry and mesh mapping (PUMA, PPM and baselines)"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("lidarmesh ") + LIDARMESH_VERSION);
    cli::Action action;
    cli::addRunCommand(app, action);
    cli::addSimulateCommand(app, action);
    cli::addEvaluateCommand(app, action);
    cli::addBenchCommand(app, action);
    cli::addStagesCommand(app, action);
    cli::addExperimentCommand(app, action);
    cli::addDecimateCommand(app, action);
    cli::addViewCommand(app, action);
    // One line, like every other error (CLI11 adds a second, "Run with --help ...").
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return std::string("lidarmesh: usage error: ") + e.what() + " (see --help)\n";
    });
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    try {
        // Every plugin of the plugin directories, before any stage is named or listed.
        addInstalledPluginDirectory();
        loadPluginDirectories();
        return action ? action() : 0;
    } catch (const ConfigError& e) {
        std::cerr << "lidarmesh: configuration error: " << e.what() << "\n";
        return 2;
    } catch (const DataError& e) {
        std::cerr << "lidarmesh: data error: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "lidarmesh: error: " << e.what() << "\n";
        return 1;
    }
}
