#include "maps/mesh_map.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "maps/detail/mesh_memory.hpp"

namespace lidarmesh {

namespace {

std::string join(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s.empty() ? "none" : s;
}

// "" when the pruner's required attributes are all provided by the mesher; else the problem.
std::string attributeMismatch(const Mesher& mesher, const std::string& mesher_type,
                              const Pruner& pruner, const std::string& pruner_type) {
    const auto provided = mesher.providedAttributes();
    for (const auto& a : pruner.requiredAttributes()) {
        if (std::find(provided.begin(), provided.end(), a) != provided.end()) continue;
        return "pruner '" + pruner_type + "' reads the vertex attribute '" + a + "', but mesher '" +
               mesher_type + "' provides: " + join(provided) +
               "; set the pruner's attribute to one of these, or use pruner: {type: none}";
    }
    return "";
}

}  // namespace

void MeshMap::Config::validate(const ConfigNode& node) const {
    require(window >= 1, node, "window", ">= 1", window);
    require(min_scans >= 1 && min_scans <= window, node, "min_scans", "in [1, window]", min_scans);
    require(remesh_every >= 1, node, "remesh_every", ">= 1", remesh_every);
    require(max_target_age >= 0, node, "max_target_age", ">= 0", max_target_age);
    require(voxel >= 0.0, node, "voxel", ">= 0", voxel);
    const auto m = mesher.create();
    const auto p = pruner.create();
    const std::string problem = attributeMismatch(*m, mesher.type(), *p, pruner.type());
    if (!problem.empty()) node["pruner"].fail(problem);
    const int every = fuser.create()->every();
    if (every > window) {
        node["fuser"].fail("fuses every " + std::to_string(every) +
                           " scans, but the window holds " + std::to_string(window) +
                           ": the global mesh would miss scans; use fuser.every <= window");
    }
}

MeshMap::MeshMap(const Config& config)
    : config_(config),
      mesher_(config.mesher.create()),
      pruner_(config.pruner.create()),
      fuser_(config.fuser.create()),
      global_(config.global_mesh.tile) {
    const std::string problem =
        attributeMismatch(*mesher_, config.mesher.type(), *pruner_, config.pruner.type());
    if (!problem.empty()) throw ConfigError("map 'mesh': " + problem);
    if (config_.async) {
        worker_ = std::make_unique<maps_detail::RemeshWorker>(
            [this](const maps_detail::RemeshJob& job) { run(job); });
    }
}

MeshMap::~MeshMap() { worker_.reset(); }

void MeshMap::integrate(const Scan& scan, const SE3& pose) {
    if (mesher_->needsNormals() && !scan.hasNormals()) {
        throw DataError("map 'mesh': mesher '" + config_.mesher.type() +
                        "' needs point normals, but the scan has none; use normals: "
                        "{type: range_image} or {type: pca}");
    }
    window_.push_back(
        maps_detail::WindowScan::from(scan, pose, mesher_->needsNormals(), config_.voxel));
    window_bytes_ += window_.back()->memoryBytes();
    while (window_.size() > static_cast<std::size_t>(config_.window)) {
        window_bytes_ -= window_.front()->memoryBytes();
        window_.pop_front();
    }
    ++integrated_;
    ++since_remesh_;
    ++since_fusion_;
    const Due due = dueAfter(0);
    if (due.remesh) submit(due.fusion);
}

MeshMap::Due MeshMap::dueAfter(int more_scans) const {
    const int every = fuser_->every();
    const std::size_t scans = std::min(window_.size() + static_cast<std::size_t>(more_scans),
                                       static_cast<std::size_t>(config_.window));
    Due due;
    due.fusion = every > 0 && since_fusion_ + more_scans >= every;
    // A fusion re-meshes too: the global mesh takes in the window's newest mesh.
    due.remesh = due.fusion || (since_remesh_ + more_scans >= config_.remesh_every &&
                                scans >= static_cast<std::size_t>(config_.min_scans));
    return due;
}

bool MeshMap::replacesTargetOnIntegrate() const { return !worker_ && dueAfter(1).remesh; }

void MeshMap::submit(bool then_fuse) {
    maps_detail::RemeshJob job{{window_.begin(), window_.end()}, then_fuse, integrated_};
    since_remesh_ = 0;
    if (then_fuse) since_fusion_ = 0;
    if (worker_) {
        worker_->submit(std::move(job));
    } else {
        run(job);
    }
}

MeshMap::Sizes MeshMap::sizesOf(const TriangleMesh& mesh) {
    const auto bytes = maps_detail::MeshMemory::of(mesh);
    return {mesh.vertices.size(), mesh.triangles.size(), bytes.geometry, bytes.attributes};
}

void MeshMap::run(const maps_detail::RemeshJob& job) {
    if (!worker_) {
        // Synchronous: nothing reads the previous mesh before this one replaces it, so it is
        // not kept beside the mesher's working memory (Poisson's octree and matrices at
        // depth 10: 30-60 MB less at the run's peak).
        std::lock_guard<std::mutex> lock(mutex_);
        local_.reset();
    }
    const auto start = std::chrono::steady_clock::now();
    auto mesh = std::make_shared<TriangleMesh>(
        mesher_->reconstruct(maps_detail::windowCloud(job.scans, config_.voxel)));
    pruner_->prune(*mesh);
    mesh->removeUnreferencedVertices();
    if (mesh->triangle_normals.size() != mesh->triangles.size()) mesh->computeTriangleNormals();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    {
        std::lock_guard<std::mutex> lock(mutex_);
        local_ = mesh;
        local_newest_ = job.newest;
        local_sizes_ = sizesOf(*mesh);
        mesh_update_s_ = seconds;
        ++version_;
    }
    if (job.fuse) fuse(*mesh, job.scans);
}

void MeshMap::fuse(const TriangleMesh& local, const maps_detail::WindowSnapshot& scans) {
    TriangleMesh window = local;
    // On the tiles' grid first, so that the fuser's duplicate test sees what the tiles hold.
    for (auto& v : window.vertices) v = maps_detail::MeshTiles::snapped(v);
    window.vertex_attributes["view_distance"] = maps_detail::viewDistances(window.vertices, scans);
    if (window.empty()) return;
    // The fuser changes the global mesh only within its reach of the window: it gets the tiles
    // there, and the rest stays where it is (in memory or spilled).
    Eigen::Vector3d lo = window.vertices.front(), hi = lo;
    for (const auto& v : window.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    const double reach = fuser_->reach() + 1e-3;
    lo.array() -= reach;
    hi.array() += reach;
    std::lock_guard<std::mutex> lock(global_mutex_);
    TriangleMesh near = global_.take(lo, hi);
    fuser_->fuse(near, window);
    global_.put(near);
    const auto& g = config_.global_mesh;
    if (g.final_distance > 0.0) {
        std::vector<Eigen::Vector3d> origins;
        for (const auto& s : scans) origins.push_back(s->origin);
        global_.finalizeFarFrom(origins, g.final_distance, g.max_error);
    }
    publishGlobalSizes();
}

void MeshMap::publishGlobalSizes() {
    const maps_detail::MeshTiles::Sizes tiles = global_.sizes();
    std::lock_guard<std::mutex> lock(mutex_);
    global_tiles_ = tiles;
    global_sizes_ = {tiles.vertices, tiles.triangles, tiles.memory_geometry,
                     tiles.memory_attributes};
}

void MeshMap::setTileFolder(const std::string& folder) {
    if (!config_.global_mesh.spill || config_.global_mesh.final_distance <= 0.0) return;
    std::lock_guard<std::mutex> lock(global_mutex_);
    global_.spillTo(folder);
}

bool MeshMap::writeMesh(const std::string& path) const {
    {
        std::lock_guard<std::mutex> lock(global_mutex_);
        if (global_.sizes().triangles > 0) {
            global_.writePly(path);
            return true;
        }
    }
    return Map::writeMesh(path);
}

RegistrationTarget MeshMap::target() const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto age = integrated_ - local_newest_;
    if (config_.max_target_age > 0 && age > static_cast<std::uint64_t>(config_.max_target_age)) {
        return RegistrationTarget::ofMesh(nullptr, version_);
    }
    return RegistrationTarget::ofMesh(local_, version_);
}

std::shared_ptr<const TriangleMesh> MeshMap::localMesh() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return local_;
}

std::uint64_t MeshMap::localMeshCount() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return version_;
}

std::size_t MeshMap::memoryBytes() const {
    std::size_t bytes = 0;
    for (const auto& [part, b] : memoryParts()) bytes += b;
    return bytes;
}

std::vector<std::pair<std::string, std::size_t>> MeshMap::memoryParts() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return {{"window_scans", window_bytes_},
            {"local_mesh", local_sizes_.geometry_bytes},
            {"local_mesh_attributes", local_sizes_.attribute_bytes},
            {"global_mesh", global_sizes_.geometry_bytes},
            {"global_mesh_attributes", global_sizes_.attribute_bytes}};
}

std::vector<std::pair<std::string, double>> MeshMap::statistics() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return {{"local_meshes", static_cast<double>(version_)},
            {"local_vertices", static_cast<double>(local_sizes_.vertices)},
            {"local_triangles", static_cast<double>(local_sizes_.triangles)},
            {"global_vertices", static_cast<double>(global_sizes_.vertices)},
            {"global_triangles", static_cast<double>(global_sizes_.triangles)},
            {"global_tiles", static_cast<double>(global_tiles_.tiles)},
            {"global_tiles_final", static_cast<double>(global_tiles_.final_tiles)},
            {"global_tiles_spilled", static_cast<double>(global_tiles_.spilled_tiles)},
            {"global_mesh_bytes",
             static_cast<double>(global_tiles_.memory_geometry + global_tiles_.memory_attributes +
                                 global_tiles_.spilled_bytes)},
            {"mesh_update_s", mesh_update_s_}};
}

void MeshMap::finish() {
    const bool fuse_rest = fuser_->every() > 0 && since_fusion_ > 0;
    if (!worker_ && fuse_rest && since_remesh_ == 0 && local_) {
        // The local mesh is of the current window already: fuse it without re-meshing.
        fuse(*local_, {window_.begin(), window_.end()});
        since_fusion_ = 0;
    } else if (fuse_rest || since_remesh_ > 0) {
        submit(fuse_rest);
    }
    if (worker_) worker_->wait();
    // The drive is over: every tile is final (decimated, spilled) before mesh.ply is written.
    const auto& g = config_.global_mesh;
    if (g.final_distance > 0.0) {
        std::lock_guard<std::mutex> lock(global_mutex_);
        global_.finalizeFarFrom({}, 0.0, g.max_error);
        publishGlobalSizes();
    }
}

std::optional<TriangleMesh> MeshMap::mesh() const {
    {
        std::lock_guard<std::mutex> lock(global_mutex_);
        if (global_.sizes().triangles > 0) return global_.joined();
    }
    const auto local = localMesh();
    if (local) return *local;
    return std::nullopt;
}

}  // namespace lidarmesh
