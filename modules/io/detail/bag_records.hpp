#pragma once
// A walk over the records of a ROS 1 bag (format 2.0, wiki.ros.org/Bags/Format/2.0) without
// its index, for what rosbag cannot say about a bag it refuses to open: where a truncated
// recording ends, and which message of which topic it cut.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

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
};

// Never throws for a malformed file: it stops where the records stop making sense.
BagRecordWalk walkBagRecords(const std::string& path);

// "truncated ROS 1 bag: it ends at byte N, inside message K of topic T (messages 0-(K-1) of T
// are complete) ...", for the error of a bag that cannot be opened.
std::string describeTruncation(const BagRecordWalk& walk, const std::string& topic);

}  // namespace lidarmesh::io_detail
