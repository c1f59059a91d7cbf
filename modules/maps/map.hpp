#pragma once
// Stage `map`: the representation a pipeline builds from registered scans - PUMA's mesh, or a
// baseline of its comparisons (TSDF, surfels, points). Each map integrates scans its own way
// and offers a registration target for the next scan.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/point_cloud.hpp"
#include "core/registration_target.hpp"
#include "core/registry.hpp"
#include "core/scan.hpp"
#include "core/se3.hpp"
#include "core/triangle_mesh.hpp"

namespace lidarmesh {

class CheckpointWriter;
class CheckpointReader;

class Map {
public:
    virtual ~Map() = default;
    // Target kinds offered by target() (checked against the association before any data).
    virtual std::vector<TargetKind> provides() const = 0;
    // Adds a scan (sensor frame, with normals when the pipeline computes them) seen at `pose`.
    virtual void integrate(const Scan& scan, const SE3& pose) = 0;
    virtual RegistrationTarget target() const = 0;
    // True when the next integrate() will replace target() before it returns (the mesh map's
    // synchronous re-mesh). The caller can then let go of the current target first, so the
    // old target (and whatever an association built on it) is not in memory beside the work
    // that makes the new one. False by default: the target may outlive integrate().
    virtual bool replacesTargetOnIntegrate() const { return false; }
    // Bytes of the map structure as stored (for the memory-over-time plots, PUMA Fig. 4).
    virtual std::size_t memoryBytes() const = 0;
    // memoryBytes() by part, adding up to it: e.g. the mesh map's window of scans, its local
    // mesh and its global mesh, so a plot can show the mesh alone (PUMA Fig. 4 counts only it).
    virtual std::vector<std::pair<std::string, std::size_t>> memoryParts() const {
        return {{"map", memoryBytes()}};
    }
    // Named per-frame figures of the map after the last integrate() (written as one row of
    // map_stats.csv a frame; the names stay the same from frame to frame), e.g. the PPM's
    // plane fit (the PPM paper's Fig. 3) or a mesh map's vertex counts. None by default.
    virtual std::vector<std::pair<std::string, double>> statistics() const { return {}; }
    // Waits for background work; called once after the last scan.
    virtual void finish() {}
    // The map as a mesh (written to mesh.ply) or as points (written to map.ply), if it is one.
    virtual std::optional<TriangleMesh> mesh() const { return std::nullopt; }
    virtual std::optional<PointCloud> cloud() const { return std::nullopt; }
    // Writes mesh() to `path` as writePly does; false (nothing written) if the map is not a
    // mesh. A map whose mesh is not in memory at once (the mesh map's spilled tiles) streams
    // it instead.
    virtual bool writeMesh(const std::string& path) const;
    // A folder the map may write its final global mesh tiles to as it goes (spilled, with an
    // index.csv), given before the first scan: `lidarmesh run` gives <out>/mesh_tiles, staged
    // as mesh_tiles.partial until the run is complete. Callers without an output folder
    // (benchmarks, Python) do not call it.
    virtual void setTileFolder(const std::string& /*folder*/) {}

    // The surface rebuilt at corrected poses at the end of a run (loop_closure.rebuild_mesh).
    // A map that can do so more cheaply than integrate() returns true: keyframeScan() is what
    // a keyframe keeps of a scan this map integrates (sensor frame; e.g. only the rays it
    // would cast), and rebuildSurface() integrates such scans at `poses`, in order, into this
    // fresh map, knowing every pose in advance and keeping no registration target; finish()
    // then completes its mesh. The defaults keep the scan and integrate() it.
    virtual bool rebuildsSurface() const { return false; }
    virtual Scan keyframeScan(const Scan& scan) const { return scan; }
    virtual void rebuildSurface(const std::vector<SE3>& poses,
                                const std::function<Scan(std::size_t)>& scan_of) {
        for (std::size_t k = 0; k < poses.size(); ++k) integrate(scan_of(k), poses[k]);
    }

    // Checkpoints (lidarmesh run --checkpoint-every K, --resume). A map that returns true
    // saves its whole state, and a map of the same configuration load()s it and continues
    // exactly as the saved one would have (derived caches, e.g. search structures, rebuilt).
    // The others are rebuilt on resume by integrating the same scans at their saved poses
    // again (pipelines/odometry/run_checkpoint.hpp), which costs their integration of every frame
    // before the checkpoint. load() throws DataError for a checkpoint it cannot read.
    virtual bool checkpointable() const { return false; }
    virtual void save(CheckpointWriter& /*out*/) const {}
    virtual void load(CheckpointReader& /*in*/) {}
};

Registry<Map>& mapRegistry();

}  // namespace lidarmesh
