#pragma once
// Writes one run's folder so that any number in it can be traced to the run that made it:
//   config.yaml   the fully resolved configuration (written before the first frame)
//   poses.txt     KITTI 3x4, LiDAR frame, one line per input frame
//   timings.csv   per frame, per stage seconds, with the tracking status
//   memory.csv    map bytes after every frame
//   run.json      git revision, command, data, frames, wall time, metrics
//   mesh.ply / map.ply   the map, when it is a mesh or points
// Per-frame files grow as `<name>.partial`, flushed each frame, and are renamed to their final
// names only by finish(): an interrupted run never leaves a truncated poses.txt, and never
// overwrites the results of an earlier complete run.

#include <fstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "core/se3.hpp"
#include "core/timings.hpp"

namespace lidarmesh {

// The revision the binary was built from; "unknown" outside a git checkout.
std::string gitRevision();
bool gitDirty();

class RunWriter {
public:
    RunWriter(const std::string& out_dir, const std::vector<std::string>& stage_names);
    ~RunWriter();

    void writeConfig(const YAML::Node& resolved);
    void addFrame(std::size_t index, const SE3& pose, const FrameTimings& timings,
                  const std::string& status, std::size_t map_bytes);
    // Renames the per-frame files into place and writes run.json.
    void finish(nlohmann::json run_info);
    const std::string& dir() const { return dir_; }
    std::string path(const std::string& name) const { return dir_ + "/" + name; }

private:
    std::string dir_;
    std::vector<std::string> stages_;
    std::ofstream poses_, timings_, memory_;
};

}  // namespace lidarmesh
