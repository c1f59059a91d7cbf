#pragma once
// Checkpoints of `lidarmesh run` (--checkpoint-every K, --resume): every K frames the run
// writes OUT/checkpoint/state.bin (atomically: a temporary renamed over it, so a run killed
// while writing keeps the previous checkpoint), and `--resume` continues from it to the same
// results an uninterrupted run writes (timing columns aside). A checkpoint holds, in the
// archive of core/checkpoint_archive.hpp:
//   run        what must match to resume: the resolved configuration, the git revision, the
//              data, the frame range, --save-local-meshes; the next frame, the run's counters
//   writer     the per-frame files so far (poses, poses_hex, timings, memory, map_stats)
//   odometry   the poses, the adaptive gate, the map and the bootstrap map (OdometryPipeline)
// The run removes the folder once run.json is written.

#include <string>
#include <vector>

#include "core/checkpoint_archive.hpp"

namespace lidarmesh {

std::string checkpointDir(const std::string& out_dir);   // OUT/checkpoint
std::string checkpointFile(const std::string& out_dir);  // OUT/checkpoint/state.bin

// Writes the archive atomically into OUT/checkpoint/state.bin. For the kill -9 test only:
// with LIDARMESH_TEST_KILL_IN_CHECKPOINT=N in the environment, the N-th write of this process
// stops half-way through the temporary file with SIGKILL.
void writeCheckpoint(const std::string& out_dir, const CheckpointWriter& archive);
// Reads and checks OUT/checkpoint/state.bin; DataError if it is unreadable or corrupt.
CheckpointReader readCheckpoint(const std::string& out_dir);

// One value the run must share with the checkpoint to resume from it.
struct ResumeKey {
    std::string name;  // e.g. "the resolved configuration"
    std::string value;
};
void saveResumeKeys(CheckpointWriter& out, const std::vector<ResumeKey>& keys);
// ConfigError naming the first key that differs (for multi-line values, the first line that
// differs) and what to do.
void checkResumeKeys(CheckpointReader& in, const std::vector<ResumeKey>& keys);

}  // namespace lidarmesh
