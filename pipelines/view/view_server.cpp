#include "pipelines/view/view_server.hpp"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <future>
#include <map>
#include <mutex>
#include <sstream>
#include <system_error>
#include <thread>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <httplib.h>
#include <tbb/task_arena.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "fusion/mesh_decimation.hpp"
#include "io/mesh_io.hpp"
#include "io/point_cloud_io.hpp"
#include "pipelines/view/capped_nearest.hpp"
#include "pipelines/view/run_files.hpp"
#include "pipelines/view/run_scans.hpp"
#include "pipelines/view/safe_path.hpp"

namespace lidarmesh::view {

namespace fs = std::filesystem;

fs::path findWebFolder() {
    std::error_code ec;
    const fs::path exe = fs::canonical("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path().parent_path() / "share/lidarmesh/view";
        if (fs::is_regular_file(installed / "index.html", ec)) return installed;
    }
    const fs::path source = fs::path(LIDARMESH_VIEW_WEB_SOURCE_DIR);
    if (fs::is_regular_file(source / "index.html", ec)) return source;
    return {};
}

namespace {

std::string readFile(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Debian's cpp-httplib is built with brotli, and compresses text/*, application/javascript and
// application/json at brotli's highest quality whenever the browser accepts "br" (Chromium
// does for 127.0.0.1): 1.4 s for three.js's 1.2 MB module, against 3 ms sent as it is, and
// about 0.1 s for each poll of a long trajectory. So scripts and JSON go out under types
// outside that list that mean the same to the browser (application/x-javascript is one of
// HTML's JavaScript MIME types; fetch().json() reads any type).
constexpr const char* kJavaScript = "application/x-javascript; charset=utf-8";
constexpr const char* kJson = "application/x-json";

std::string contentType(const fs::path& file) {
    static const std::map<std::string, std::string> types = {{".html", "text/html; charset=utf-8"},
                                                             {".js", kJavaScript},
                                                             {".mjs", kJavaScript},
                                                             {".css", "text/css; charset=utf-8"},
                                                             {".json", kJson},
                                                             {".png", "image/png"},
                                                             {".txt", "text/plain; charset=utf-8"},
                                                             {".csv", "text/plain; charset=utf-8"},
                                                             {".yaml", "text/plain; charset=utf-8"},
                                                             {".md", "text/plain; charset=utf-8"}};
    const auto it = types.find(file.extension().string());
    // Anything else (PLY, *.partial, ...) as bytes.
    return it == types.end() ? "application/octet-stream" : it->second;
}

void refuse(httplib::Response& res, int status, const std::string& why) {
    res.status = status;
    res.set_content(nlohmann::json{{"error", why}}.dump(), kJson);
}

void sendJson(httplib::Response& res, const nlohmann::json& j) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(j.dump(), kJson);
}

}  // namespace

struct ViewServer::Impl {
    ViewFolder folder;
    fs::path web, three;
    ViewOptions options;
    httplib::Server server;

    // A run's browser mesh, remade when its file changes (a live run's live_mesh.ply): the
    // coarse level at once, the fine one by a thread of its own, published when done.
    struct MeshEntry {
        std::string stamp;
        std::shared_ptr<const BrowserMesh> coarse, fine;
        double read_seconds = 0.0, fine_seconds = 0.0;
        double coarse_cell = 0.0;
        std::string fine_error;  // why the fine level failed, if it did
    };
    struct GroundTruth {
        std::unique_ptr<CappedNearest> tree;
        double read_seconds = 0.0, index_seconds = 0.0;
    };
    std::mutex build_mutex;  // one run's mesh read and made at a time
    std::mutex mesh_mutex;   // guards the maps and the entries' fields
    std::map<fs::path, std::shared_ptr<MeshEntry>> meshes;
    std::map<fs::path, std::shared_ptr<const GroundTruth>> ground_truth;
    std::thread warm;
    std::map<fs::path, std::shared_ptr<RunScans>> scans;  // guarded by mesh_mutex

    std::shared_ptr<RunScans> runScans(const fs::path& dir) {
        std::lock_guard<std::mutex> lock(mesh_mutex);
        auto& s = scans[dir];
        if (!s) s = std::make_shared<RunScans>(dir, options.data, options.sequence);
        return s;
    }

    // The run folder that ?run= names: one of the folder's runs, or refused.
    std::optional<fs::path> runDir(const httplib::Request& req) {
        const std::string run = req.has_param("run") ? req.get_param_value("run") : "";
        if (run.empty()) {
            if (folder.kind == FolderKind::Run) return folder.root;
            return std::nullopt;
        }
        const auto dir = resolveInside(folder.root, run);
        if (!dir || !fs::is_directory(*dir) || !isRunFolder(*dir)) return std::nullopt;
        return dir;
    }

    std::shared_ptr<const GroundTruth> groundTruth(const fs::path& dir) {
        {
            std::lock_guard<std::mutex> lock(mesh_mutex);
            if (const auto it = ground_truth.find(dir); it != ground_truth.end()) return it->second;
        }
        auto gt = std::make_shared<GroundTruth>();
        auto file = groundTruthCloud(dir);
        std::error_code ec;
        if (!file && !options.data.empty() &&
            fs::is_regular_file(fs::path(options.data) / "ground_truth.ply", ec)) {
            file = fs::path(options.data) / "ground_truth.ply";  // a run in progress, --data
        }
        if (file) {
            const auto start = std::chrono::steady_clock::now();
            const std::vector<Eigen::Vector3d> points = readPointCloud(file->string());
            gt->read_seconds = seconds(start);
            gt->tree = std::make_unique<CappedNearest>(points, kErrorCap);
            gt->index_seconds = seconds(start) - gt->read_seconds;
        }
        std::lock_guard<std::mutex> lock(mesh_mutex);
        return ground_truth[dir] = gt;
    }

    // A copy of the run's current entry (its levels shared), made if its file is new;
    // nullopt if the run has no mesh yet.
    std::optional<MeshEntry> mesh(const fs::path& dir) {
        const auto file = runMeshFile(dir);
        if (!file) return std::nullopt;
        const std::string stamp = fileStamp(*file);
        std::lock_guard<std::mutex> build(build_mutex);
        {
            std::lock_guard<std::mutex> lock(mesh_mutex);
            const auto it = meshes.find(dir);
            if (it != meshes.end() && it->second->stamp == stamp) return *it->second;
        }
        const auto start = std::chrono::steady_clock::now();
        // The ground truth (points and their grid: the longest part) meanwhile, on a thread
        // of its own: read and indexed while the mesh is read and clustered.
        std::future<std::shared_ptr<const GroundTruth>> gt_future =
            std::async(std::launch::async, [this, dir] { return groundTruth(dir); });
        auto input = std::make_shared<const TriangleMesh>(readPly(file->string()));
        const double read_s = seconds(start);
        auto entry = std::make_shared<MeshEntry>();
        entry->stamp = stamp;
        const Eigen::Vector3d origin = meshOrigin(*input);
        // The coarse level within a triangle budget that draws at interactive rates in a
        // software renderer: the grid doubled until the mesh fits (one pass each).
        double cell = options.mesh.coarse_cell;
        TriangleMesh coarse = clusterVertices(*input, cell);
        while (coarse.triangles.size() > options.mesh.coarse_triangles && cell < 16.0) {
            cell *= 1.5;
            coarse = clusterVertices(*input, cell);
        }
        entry->coarse_cell = cell;
        const double cluster_s = seconds(start) - read_s;
        const auto gt = gt_future.get();
        const double gt_wait_s = seconds(start) - read_s - cluster_s;
        entry->coarse = std::make_shared<BrowserMesh>(
            makeBrowserLevel(*input, coarse, gt->tree.get(), origin, options.mesh));
        entry->read_seconds = seconds(start);
        std::fprintf(stderr,
                     "lidarmesh view: %s: %zu triangles read in %.1f s, coarse level (%.2f m "
                     "grid, %zu triangles) %.1f s; ground truth (%zu points read in %.1f s, "
                     "indexed in %.1f s, alongside) waited for %.1f s; mesh ready in %.1f s\n",
                     file->string().c_str(), input->triangles.size(), read_s, cell,
                     coarse.triangles.size(), cluster_s,
                     gt->tree ? gt->tree->size() : std::size_t{0}, gt->read_seconds,
                     gt->index_seconds, gt_wait_s, entry->read_seconds);
        {
            std::lock_guard<std::mutex> lock(mesh_mutex);
            meshes[dir] = entry;
            // A newer mesh of the same run replaces a job not yet started (a live run).
            fine_jobs[dir] = FineJob{entry, input, gt, origin};
            if (!fine_worker.joinable()) fine_worker = std::thread([this] { fineLoop(); });
        }
        fine_ready.notify_one();
        return *entry;
    }

    static double seconds(std::chrono::steady_clock::time_point since) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
    }

    // The fine levels, made one at a time by one thread, the newest mesh of each run only.
    struct FineJob {
        std::shared_ptr<MeshEntry> entry;
        std::shared_ptr<const TriangleMesh> input;
        std::shared_ptr<const GroundTruth> gt;
        Eigen::Vector3d origin;
    };
    std::map<fs::path, FineJob> fine_jobs;  // guarded by mesh_mutex
    std::condition_variable fine_ready;
    bool stopping = false;
    std::thread fine_worker;

    void fineLoop() {
        // On one core, at a lower priority: the browser on the same machine (and the run a
        // live view follows) keep the others. Measured on a 600-frame drive on 2 cores: with
        // both cores, the page took 6 s instead of 2 to open.
        setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
        tbb::task_arena one_core(1);
        for (;;) {
            FineJob job;
            {
                std::unique_lock<std::mutex> lock(mesh_mutex);
                fine_ready.wait(lock, [this] { return stopping || !fine_jobs.empty(); });
                if (stopping) return;
                job = std::move(fine_jobs.begin()->second);
                fine_jobs.erase(fine_jobs.begin());
            }
            const auto t0 = std::chrono::steady_clock::now();
            std::shared_ptr<const BrowserMesh> fine;
            std::string error;
            try {
                one_core.execute([&] {
                    MeshDecimationConfig config;
                    config.max_error = options.mesh.max_error;
                    fine = std::make_shared<BrowserMesh>(
                        makeBrowserLevel(*job.input, decimateMesh(*job.input, config),
                                         job.gt->tree.get(), job.origin, options.mesh));
                });
            } catch (const std::exception& e) {
                error = e.what();
            }
            std::lock_guard<std::mutex> lock(mesh_mutex);
            job.entry->fine = fine;
            job.entry->fine_error = error;
            job.entry->fine_seconds = seconds(t0);
            if (fine) {
                std::fprintf(stderr,
                             "lidarmesh view: fine level (within %.3f m, %zu triangles) %.1f s\n",
                             options.mesh.max_error, fine->triangles, job.entry->fine_seconds);
            }
        }
    }

    static nlohmann::json levelJson(const std::shared_ptr<const BrowserMesh>& level) {
        if (!level) return nullptr;
        return {{"tiles", level->tiles.size()},
                {"triangles", level->triangles},
                {"vertices", level->vertices}};
    }

    nlohmann::json folderJson() {
        nlohmann::json j;
        j["kind"] = folder.kind == FolderKind::Run ? "run" : "experiment";
        j["name"] = folder.root.filename().string();
        // An experiment's runs as they are now (a run may have started since).
        const auto runs =
            folder.kind == FolderKind::Experiment ? findRuns(folder.root) : folder.runs;
        j["runs"] = nlohmann::json::array();
        for (const auto& run : runs) {
            const fs::path dir = run.empty() ? folder.root : folder.root / run;
            nlohmann::json r = runStatus(dir);
            r["path"] = run;
            std::ifstream in(dir / "run.json");
            if (in) {
                const auto info = nlohmann::json::parse(in, nullptr, false);
                if (!info.is_discarded()) {
                    for (const char* key : {"metrics", "mean_hz", "wall_time_s", "peak_rss_bytes",
                                            "lost_frames", "config_file"}) {
                        if (info.contains(key)) r[key] = info[key];
                    }
                }
            }
            j["runs"].push_back(r);
        }
        std::ifstream summary(folder.root / "summary.json");
        if (summary) {
            const auto s = nlohmann::json::parse(summary, nullptr, false);
            if (!s.is_discarded()) j["summary"] = s;
        }
        return j;
    }

    void serveFile(const fs::path& base, const std::string& request, httplib::Response& res) {
        const auto file = resolveInside(base, request);
        if (!file || !fs::is_regular_file(*file)) {
            refuse(res, 404, "no such file under the served folder");
            return;
        }
        // nosniff: a file of the folder is never taken for a script or a page it is not.
        res.set_header("X-Content-Type-Options", "nosniff");
        res.set_content(readFile(*file), contentType(*file));
    }

    void routes() {
        server.Get("/", [this](const httplib::Request&, httplib::Response& res) {
            serveFile(web, "index.html", res);
        });
        server.Get(R"(/web/(.+))", [this](const httplib::Request& req, httplib::Response& res) {
            serveFile(web, req.matches[1], res);
        });
        server.Get(R"(/three/(.+))", [this](const httplib::Request& req, httplib::Response& res) {
            const std::string path = req.matches[1];
            if (path.rfind("build/", 0) != 0 && path.rfind("examples/jsm/", 0) != 0) {
                refuse(res, 404, "only three.js's build/ and examples/jsm/ are served");
                return;
            }
            serveFile(three, path, res);
        });
        server.Get(R"(/files/(.*))", [this](const httplib::Request& req, httplib::Response& res) {
            serveFile(folder.root, req.matches[1], res);
        });
        server.Get("/api/folder", [this](const httplib::Request&, httplib::Response& res) {
            sendJson(res, folderJson());
        });
        server.Get("/api/trajectory", [this](const httplib::Request& req, httplib::Response& res) {
            const auto dir = runDir(req);
            if (!dir) return refuse(res, 404, "no such run in the served folder");
            nlohmann::json j = runTrajectory(*dir);
            if (j["ground_truth"].is_null()) {
                // A run in progress: the ground truth from its data (--data), if known.
                try {
                    const std::vector<double> truth =
                        runScans(*dir)->groundTruth(j["frames"].get<std::size_t>());
                    const auto& estimate = j["estimate"];
                    if (!truth.empty()) {
                        nlohmann::json error = nlohmann::json::array();
                        for (std::size_t i = 0; i + 2 < truth.size() && i + 2 < estimate.size();
                             i += 3) {
                            error.push_back(
                                std::hypot(estimate[i].get<double>() - truth[i],
                                           estimate[i + 1].get<double>() - truth[i + 1],
                                           estimate[i + 2].get<double>() - truth[i + 2]));
                        }
                        j["ground_truth"] = truth;
                        j["error_m"] = error;
                    }
                } catch (const DataError&) {
                    // No data known (yet): the trajectory alone.
                }
            }
            sendJson(res, j);
        });
        server.Get("/api/status", [this](const httplib::Request& req, httplib::Response& res) {
            const auto dir = runDir(req);
            if (!dir) return refuse(res, 404, "no such run in the served folder");
            sendJson(res, runStatus(*dir));
        });
        server.Get("/api/mesh", [this](const httplib::Request& req, httplib::Response& res) {
            const auto dir = runDir(req);
            if (!dir) return refuse(res, 404, "no such run in the served folder");
            const auto m = mesh(*dir);
            if (!m) return sendJson(res, {{"stamp", nullptr}});
            const Eigen::Vector3d& o = m->coarse->origin;
            sendJson(res, {{"stamp", m->stamp},
                           {"origin", {o.x(), o.y(), o.z()}},
                           {"input_triangles", m->coarse->input_triangles},
                           {"has_error", m->coarse->has_error},
                           {"max_error_m", options.mesh.max_error},
                           {"coarse_cell_m", m->coarse_cell},
                           {"coarse", levelJson(m->coarse)},
                           {"fine", levelJson(m->fine)},
                           {"fine_error", m->fine_error},
                           {"read_and_coarse_s", m->read_seconds},
                           {"fine_s", m->fine ? nlohmann::json(m->fine_seconds) : nullptr}});
        });
        server.Get("/api/mesh/tile", [this](const httplib::Request& req, httplib::Response& res) {
            const auto dir = runDir(req);
            if (!dir) return refuse(res, 404, "no such run in the served folder");
            const auto m = mesh(*dir);
            std::size_t i = 0;
            try {
                i = std::stoul(req.get_param_value("i"));
            } catch (const std::exception&) {
                return refuse(res, 400, "i: a tile number");
            }
            const bool fine = req.get_param_value("lod") == "fine";
            const auto level = !m ? nullptr : fine ? m->fine : m->coarse;
            if (!level || i >= level->tiles.size()) return refuse(res, 404, "no such tile");
            // The stamp lets the page drop tiles of a mesh that has since been replaced.
            res.set_header("X-Mesh-Stamp", m->stamp);
            res.set_header("Cache-Control", "no-store");
            res.set_content(level->tiles[i], "application/octet-stream");
        });
        server.Get("/api/points", [this](const httplib::Request& req, httplib::Response& res) {
            const auto dir = runDir(req);
            if (!dir) return refuse(res, 404, "no such run in the served folder");
            std::error_code ec;
            if (!fs::is_regular_file(*dir / "map.ply", ec)) {
                // No point map (a mesh map's run): no points, not an error.
                return res.set_content(encodePoints({}, Eigen::Vector3d::Zero()),
                                       "application/octet-stream");
            }
            const auto m = mesh(*dir);
            const Eigen::Vector3d origin = m ? m->coarse->origin : Eigen::Vector3d::Zero();
            res.set_content(encodePoints(readPointCloud((*dir / "map.ply").string()), origin),
                            "application/octet-stream");
        });
        server.Get("/api/scan", [this](const httplib::Request& req, httplib::Response& res) {
            const auto dir = runDir(req);
            if (!dir) return refuse(res, 404, "no such run in the served folder");
            std::size_t frame = 0;
            try {
                frame = std::stoul(req.get_param_value("frame"));
            } catch (const std::exception&) {
                return refuse(res, 400, "frame: a frame number");
            }
            const auto m = mesh(*dir);
            const Eigen::Vector3d origin = m ? m->coarse->origin : Eigen::Vector3d::Zero();
            try {
                res.set_content(encodePoints(runScans(*dir)->scan(frame, 60000), origin),
                                "application/octet-stream");
            } catch (const DataError& e) {
                // Not a failure of the page: the run has no scans to show (yet).
                res.set_header("X-No-Scan", e.what());
                res.set_content(encodePoints({}, origin), "application/octet-stream");
            }
        });
        server.set_exception_handler(
            [](const httplib::Request&, httplib::Response& res, std::exception_ptr e) {
                std::string what = "error";
                try {
                    std::rethrow_exception(e);
                } catch (const std::exception& x) {
                    what = x.what();
                } catch (...) {
                }
                refuse(res, 500, what);
            });
    }
};

ViewServer::ViewServer(ViewFolder folder, fs::path web, ViewOptions options)
    : impl_(std::make_unique<Impl>()) {
    impl_->folder = std::move(folder);
    impl_->web = std::move(web);
    impl_->three = impl_->web / "node_modules/three";
    impl_->options = std::move(options);
    impl_->routes();
}

ViewServer::~ViewServer() {
    stop();
    if (impl_->warm.joinable()) impl_->warm.join();
    {
        std::lock_guard<std::mutex> lock(impl_->mesh_mutex);
        impl_->stopping = true;
    }
    impl_->fine_ready.notify_all();
    if (impl_->fine_worker.joinable()) impl_->fine_worker.join();
}

void ViewServer::run(const std::function<void(const std::string&)>& on_ready) {
    int port = impl_->options.port;
    if (port == 0) {
        port = impl_->server.bind_to_any_port(impl_->options.bind);
    } else if (!impl_->server.bind_to_port(impl_->options.bind, port)) {
        port = -1;
    }
    if (port < 0) {
        throw DataError("view: cannot listen on " + impl_->options.bind + ":" +
                        std::to_string(impl_->options.port) +
                        " (in use, or not an address of this machine); pick another --port");
    }
    // The first run's mesh is made while the browser opens, so that it is ready when asked for.
    impl_->warm = std::thread([this] {
        try {
            const auto& runs = impl_->folder.runs;
            if (!runs.empty())
                impl_->mesh(runs[0].empty() ? impl_->folder.root : impl_->folder.root / runs[0]);
        } catch (const std::exception&) {
            // Reported to the page when it asks for the mesh.
        }
    });
    on_ready("http://" + impl_->options.bind + ":" + std::to_string(port) + "/");
    impl_->server.listen_after_bind();
}

void ViewServer::stop() { impl_->server.stop(); }

}  // namespace lidarmesh::view
