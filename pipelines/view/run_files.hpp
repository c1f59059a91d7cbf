#pragma once
// The files of a run folder as the viewer reads them, finished or in progress: `lidarmesh run`
// writes poses.txt.partial, timings.csv.partial, ... while it goes and renames them at the end,
// and with --live-mesh K the map's mesh so far as live_mesh.ply every K frames.

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace lidarmesh::view {

// dir/name if it exists, else dir/name.partial if that does, else nullopt.
std::optional<std::filesystem::path> runFile(const std::filesystem::path& dir,
                                             const std::string& name);

// True while the run writes: poses.txt.partial is there and poses.txt is not.
bool runInProgress(const std::filesystem::path& dir);

// The mesh to show: mesh.ply once the run is done, live_mesh.ply while it goes.
std::optional<std::filesystem::path> runMeshFile(const std::filesystem::path& dir);

// Changes whenever the file is replaced or grows: its path, size and modification time.
std::string fileStamp(const std::filesystem::path& file);

// run.json's "data_path"/ground_truth.ply (the simulator's ground-truth points), if both exist.
std::optional<std::filesystem::path> groundTruthCloud(const std::filesystem::path& dir);

// {"frames", "live", "estimate": [x,y,z,...], "ground_truth": [...] or null,
//  "error_m": per frame |t_est - t_gt| or null, "time_s": per frame total or null,
//  "status": per frame, "mesh": stamp or null}. Incomplete last lines (a run that is writing)
// are left out.
nlohmann::json runTrajectory(const std::filesystem::path& dir);

// The little that live mode polls: {"frames", "live", "mesh"}.
nlohmann::json runStatus(const std::filesystem::path& dir);

}  // namespace lidarmesh::view
