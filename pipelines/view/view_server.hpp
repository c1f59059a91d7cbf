#pragma once
// `lidarmesh view`'s HTTP server (cpp-httplib): the page, three.js, and the data of the folder
// it was given, every file through resolveInside (safe_path.hpp).
//
//   GET /                      the page (web/index.html); /web/*: its modules
//   GET /three/*               three.js (node_modules/three: build/ and examples/jsm/ only)
//   GET /api/folder            {"kind": "run"|"experiment", "name", "runs": [...], "summary"}
//   GET /api/trajectory?run=R  run_files.hpp runTrajectory
//   GET /api/status?run=R      run_files.hpp runStatus (what live mode polls)
//   GET /api/mesh?run=R        the browser mesh's figures and tile count (browser_mesh.hpp)
//   GET /api/mesh/tile?run=R&i=N   one tile, binary
//   GET /api/points?run=R      the point map (map.ply), binary
//   GET /api/scan?run=R&frame=F   frame F's scan in the map's frame (run_scans.hpp), binary
//   GET /files/PATH            any file under the folder (e.g. run.json), as it is
// R is a run's path relative to the folder ("" for a run folder).

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "pipelines/view/browser_mesh.hpp"
#include "pipelines/view/view_folder.hpp"

namespace lidarmesh::view {

struct ViewOptions {
    std::string bind = "127.0.0.1";
    int port = 8080;  // 0: any free port (printed)
    BrowserMeshOptions mesh;
    // The data of a run in progress (which names it in run.json only at the end): ground-truth
    // colours, positions and scans while it goes. Empty: none.
    std::string data, sequence;
};

// The page's files: PREFIX/share/lidarmesh/view next to an installed binary, else the source
// tree's pipelines/view/web (a build tree). Empty if neither has index.html.
std::filesystem::path findWebFolder();

class ViewServer {
public:
    ViewServer(ViewFolder folder, std::filesystem::path web, ViewOptions options);
    ~ViewServer();
    // Binds (DataError naming the address if it cannot), calls on_ready with the URL, and
    // serves until stop().
    void run(const std::function<void(const std::string& url)>& on_ready);
    void stop();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace lidarmesh::view
