// bagIndexProblem: what BagSource checks before rosbag_storage opens a bag. rosbag seeks to
// the positions the bag header and the index give and reads a length there, allocating it as
// read, and reads a message at its index offset inside the chunk's buffer without a bounds
// check; so each position must be one the record walk found.
#include <cstdint>
#include <string>

#include "io/detail/bag_records.hpp"

namespace lidarmesh::io_detail {

namespace {

// rosbag holds a whole chunk in memory; recorders write chunks of about 768 KiB (one message
// more at most), so 1 GiB is far above any real chunk and far below an allocation that fails.
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{1} << 30;

std::string chunkProblem(std::uint64_t pos, const BagRecordWalk::Chunk& chunk) {
    const std::string where = "the chunk at byte " + std::to_string(pos);
    if (chunk.compression != "none" && chunk.compression != "bz2" && chunk.compression != "lz4") {
        return where + " has compression '" + chunk.compression + "', not none, bz2 or lz4";
    }
    if (chunk.compression == "none" && chunk.size != chunk.data_size) {
        return where + " is uncompressed but its size " + std::to_string(chunk.size) +
               " is not its " + std::to_string(chunk.data_size) + " data bytes";
    }
    if (chunk.size > kMaxChunkBytes) {
        return where + " says it holds " + std::to_string(chunk.size) +
               " bytes uncompressed, more than 1 GiB";
    }
    for (const std::uint64_t offset : chunk.indexed) {
        // A message record starts with two 4-byte lengths.
        const bool fits = chunk.compression == "none" ? chunk.messages.count(offset) > 0
                                                      : offset + 8 <= chunk.size;
        if (!fits) {
            return where + ": its index points at byte " + std::to_string(offset) +
                   " of it, where no message starts";
        }
    }
    return "";
}

}  // namespace

std::string bagIndexProblem(const BagRecordWalk& walk) {
    if (!walk.unreadable.empty()) return walk.unreadable;
    if (walk.records.count(walk.index_pos) == 0) {
        return "the bag header's index_pos " + std::to_string(walk.index_pos) +
               " is not the start of a record";
    }
    for (const std::uint64_t pos : walk.chunk_infos) {
        if (walk.chunks.count(pos) == 0) {
            return "a chunk info record names a chunk at byte " + std::to_string(pos) +
                   ", where there is none";
        }
    }
    for (const auto& [pos, chunk] : walk.chunks) {
        std::string problem = chunkProblem(pos, chunk);
        if (!problem.empty()) return problem;
    }
    return "";
}

}  // namespace lidarmesh::io_detail
