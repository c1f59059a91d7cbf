#pragma once
// Writes one run's folder so that any number in it can be traced to the run that made it:
//   config.yaml   the fully resolved configuration (written before the first frame)
//   poses.txt     KITTI 3x4, LiDAR frame, one line per input frame
//   poses_hex.txt the same poses as C99 hexadecimal floats (%a), exact to the last bit
//   timings.csv   per frame, per stage seconds, with the tracking status, ICP iterations and
//                 correspondences
//   memory.csv    map bytes after every frame, the map's parts (Map::memoryParts), and the
//                 process's resident set (process_rss)
//   map_stats.csv the map's per-frame figures (Map::statistics), when it has any
//   run.json      lidarmesh version, git revision, command, data, frames, wall time, metrics
//   mesh.ply / map.ply   the map, when it is a mesh or points
//   local_meshes/        with --save-local-meshes K, every K-th local mesh
// Every file is written as `<name>.partial` (per-frame files grow so, flushed each frame) and
// renamed to its final name only by finish(), once all of them are complete, run.json last: a
// run that is interrupted or fails (bad data, a full disk) never leaves a truncated poses.txt,
// and never overwrites any file of an earlier complete run in the same folder.

#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "core/se3.hpp"
#include "core/timings.hpp"

namespace lidarmesh {

class CheckpointWriter;
class CheckpointReader;

// The revision the binary was built from; "unknown" outside a git checkout.
std::string gitRevision();
bool gitDirty();

// What the map reports after a frame.
struct MapFrame {
    std::size_t bytes = 0;
    std::vector<std::pair<std::string, std::size_t>> memory_parts;
    std::vector<std::pair<std::string, double>> statistics;
    std::size_t process_rss = 0;  // the whole process's resident set, bytes
};

// How a frame was registered: its tracking status and the ICP's work (timings.csv).
struct FrameTrack {
    std::string status;
    int iterations = 0;
    std::size_t correspondences = 0;
    double gate = 0.0;  // the association's outlier gate [m]
};

class RunWriter {
public:
    RunWriter(const std::string& out_dir, const std::vector<std::string>& stage_names);
    ~RunWriter();

    void writeConfig(const YAML::Node& resolved);
    // The columns of memory.csv and map_stats.csv are the names of the first frame's parts
    // and statistics; a name missing in a later frame is written as 0.
    void addFrame(std::size_t index, const SE3& pose, const FrameTimings& timings,
                  const FrameTrack& track, const MapFrame& map);
    // Writes run.json, then renames every file of the run into place.
    void finish(nlohmann::json run_info);
    // Where to write the file `name` of the run (mesh.ply, ...): `name`.partial, renamed to
    // `name` by finish() if it exists by then.
    std::string staged(const std::string& name);
    // The same for a folder the run fills as it goes (mesh_tiles/, local_meshes/): what an
    // earlier failed run left under `name`.partial is removed, unless this run resumes it.
    // finish() replaces an earlier run's `name` whole.
    std::string stagedFolder(const std::string& name, bool resume);
    const std::string& dir() const { return dir_; }
    // What the per-frame files hold so far, and their columns (a run's checkpoint); restore()
    // puts them back as they were saved, to be continued by addFrame (run_checkpoint.cpp).
    void save(CheckpointWriter& out);
    void restore(CheckpointReader& in);
    std::string path(const std::string& name) const { return dir_ + "/" + name; }

private:
    std::string dir_;
    std::vector<std::string> stages_;
    std::ofstream poses_, poses_hex_, timings_, memory_, stats_;
    std::vector<std::string> memory_columns_, stats_columns_;
    std::vector<std::string> staged_;  // written elsewhere as .partial, renamed by finish()
    bool first_frame_ = true;
};

}  // namespace lidarmesh
