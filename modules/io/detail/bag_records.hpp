#pragma once
// A walk over the records of a ROS 1 bag (format 2.0, wiki.ros.org/Bags/Format/2.0) without
// its index, for what rosbag cannot say about a bag it refuses to open: where a truncated
// recording ends, and which message of which topic it cut; and, before rosbag opens a bag, the
// positions its index points to. rosbag_storage trusts every length and offset in the file (a
// record length is allocated as read, a message offset is read from without a bounds check),
// so BagSource hands it only bags whose index points at records this walk found.

#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace lidarmesh::io_detail {

struct BagRecordWalk {
    bool is_bag = false;     // starts with "#ROSBAG V2.0"
    bool truncated = false;  // the file ends inside a record or before its index
    std::uint64_t file_size = 0;
    std::uint64_t index_pos = 0;                  // where the bag header says the index starts
    std::map<std::string, std::size_t> complete;  // messages read whole, per topic
    std::string cut_topic;                        // the topic of the message the end cut, if known
    bool cut_in_compressed_chunk = false;         // the cut is inside a bz2 / lz4 chunk
    bool end_in_index = false;                    // the file ends inside the index

    // What the index points to, and what is there (positions are byte offsets in the file).
    struct Chunk {
        std::string compression;      // "none", "bz2", "lz4" or what the header says
        std::uint64_t size = 0;       // uncompressed data bytes (the header's `size`)
        std::uint64_t data_size = 0;  // data bytes in the file
        // Uncompressed chunks: where a message read may start, relative to its data: a message
        // record, or connection records right before one.
        std::set<std::uint64_t> messages;
        // The message offsets its index data records give (relative to its uncompressed data).
        std::vector<std::uint64_t> indexed;
    };
    std::set<std::uint64_t> records;         // where each record starts
    std::map<std::uint64_t, Chunk> chunks;   // by the position of the chunk record
    std::vector<std::uint64_t> chunk_infos;  // the chunk_pos of each chunk info record
    std::string unreadable;                  // a record this walk could not make sense of
};

// Never throws for a malformed file: it stops where the records stop making sense.
BagRecordWalk walkBagRecords(const std::string& path);

// "truncated ROS 1 bag: it ends at byte N, inside message K of topic T (messages 0-(K-1) of T
// are complete) ...", for the error of a bag that cannot be opened.
std::string describeTruncation(const BagRecordWalk& walk, const std::string& topic);

// Why rosbag must not open the bag of a complete walk: "the bag header's index_pos 123 is not
// the start of a record", a chunk info naming no chunk, an index entry pointing at no message
// of its chunk, a compressed chunk above 1 GiB or of unknown compression; "" when there is
// nothing of the sort. (A compressed chunk's records are checked by offset only: their
// lengths are inside the compressed data.)
std::string bagIndexProblem(const BagRecordWalk& walk);

}  // namespace lidarmesh::io_detail
