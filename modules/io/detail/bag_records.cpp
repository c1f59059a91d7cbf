#include "io/detail/bag_records.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include "io/detail/files.hpp"

namespace lidarmesh::io_detail {

namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::uint8_t kOpMessage = 0x02, kOpBagHeader = 0x03, kOpIndexData = 0x04, kOpChunk = 0x05,
                       kOpChunkInfo = 0x06, kOpConnection = 0x07;
constexpr std::uint32_t kIndexEntryBytes = 12;  // time (sec, nsec) and offset, u32 each

class RecordReader {
public:
    explicit RecordReader(const std::string& path) : in_(path, std::ios::binary) {}

    bool good() const { return static_cast<bool>(in_); }
    std::uint64_t position() { return static_cast<std::uint64_t>(in_.tellg()); }

    bool read(void* out, std::size_t n) {
        in_.read(static_cast<char*>(out), static_cast<std::streamsize>(n));
        return static_cast<std::size_t>(in_.gcount()) == n;
    }
    bool readU32(std::uint32_t& v) { return read(&v, sizeof v); }
    bool skip(std::uint64_t n, std::uint64_t file_size) {
        const std::uint64_t to = position() + n;
        if (to > file_size) return false;
        in_.seekg(static_cast<std::streamoff>(to));
        return static_cast<bool>(in_);
    }

private:
    std::ifstream in_;
};

using Fields = std::map<std::string, std::string>;

// The name=value fields of a record header (or of a connection record's data). `well_formed`:
// the fields' lengths cover the bytes exactly and each field has a '=' - ROS's own header
// parser (ros::Header::parse) reads a field at the length it says, past the end if need be.
Fields parseHeader(const std::string& bytes, bool& well_formed) {
    Fields fields;
    std::size_t at = 0;
    well_formed = true;
    while (at < bytes.size()) {
        std::uint32_t len = 0;
        if (bytes.size() - at < 4) break;
        std::memcpy(&len, bytes.data() + at, 4);
        at += 4;
        if (len > bytes.size() - at) break;
        const std::string field = bytes.substr(at, len);
        at += len;
        const auto eq = field.find('=');
        if (eq == std::string::npos) well_formed = false;
        if (eq != std::string::npos) fields[field.substr(0, eq)] = field.substr(eq + 1);
    }
    if (at != bytes.size()) well_formed = false;
    return fields;
}

template <class T>
T fieldValue(const Fields& fields, const char* name) {
    T v{};
    const auto it = fields.find(name);
    if (it != fields.end() && it->second.size() == sizeof(T)) {
        std::memcpy(&v, it->second.data(), sizeof(T));
    }
    return v;
}

std::uint8_t opOf(const Fields& fields) { return fieldValue<std::uint8_t>(fields, "op"); }

// The message offsets of an index data record (version 1: `count` entries of time and
// offset), added to the chunk it follows. rosbag reads `count` entries whatever the record's
// length, so the two must agree. False if the file ends inside the data.
bool readIndexData(RecordReader& in, const Fields& fields, std::uint32_t data_len,
                   BagRecordWalk& walk, BagRecordWalk::Chunk* chunk) {
    const std::uint64_t count = fieldValue<std::uint32_t>(fields, "count");
    if (data_len > walk.file_size - in.position()) return false;
    std::string data(data_len, '\0');
    if (!in.read(data.data(), data_len)) return false;
    if (walk.unreadable.empty() && (!chunk || fieldValue<std::uint32_t>(fields, "ver") != 1 ||
                                    count * kIndexEntryBytes != data_len)) {
        walk.unreadable =
            "an index data record that is not version 1 with count x 12 bytes, "
            "or follows no chunk";
    }
    if (!chunk) return true;
    for (std::uint64_t i = 0; i + kIndexEntryBytes <= data.size(); i += kIndexEntryBytes) {
        std::uint32_t offset = 0;
        std::memcpy(&offset, data.data() + i + 8, sizeof offset);
        chunk->indexed.push_back(offset);
    }
    return true;
}

}  // namespace

BagRecordWalk walkBagRecords(const std::string& path) {
    BagRecordWalk walk;
    std::error_code ec;
    walk.file_size = std::filesystem::file_size(path, ec);
    RecordReader in(path);
    char magic[sizeof kMagic - 1];
    if (ec || !in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0) {
        return walk;
    }
    walk.is_bag = true;
    std::map<std::uint32_t, std::string> topics;  // connection id -> topic
    bool clean_end = false;                       // the file ends between two records
    // The uncompressed chunk whose records are being read (data_end 0: none), and the chunk
    // that index data records belong to (they follow their chunk).
    BagRecordWalk::Chunk* open_chunk = nullptr;
    std::uint64_t data_start = 0, data_end = 0;
    BagRecordWalk::Chunk* last_chunk = nullptr;
    std::vector<std::uint64_t> pending;  // connection records of the open chunk since a message
    while (true) {
        walk.end_in_index = walk.index_pos > 0 && in.position() >= walk.index_pos;
        const std::uint64_t at = in.position();
        if (at == walk.file_size) {
            clean_end = true;
            break;
        }
        if (open_chunk && at >= data_end) {
            open_chunk = nullptr;
            pending.clear();
        }
        walk.records.insert(at);
        std::uint32_t header_len = 0;
        // Lengths are checked against the bytes left before anything is allocated.
        if (!in.readU32(header_len) || header_len > walk.file_size - in.position()) break;
        std::string header(header_len, '\0');
        if (!in.read(header.data(), header_len)) break;
        bool well_formed = true;
        const Fields fields = parseHeader(header, well_formed);
        if (!well_formed && walk.unreadable.empty()) {
            walk.unreadable = "the record header at byte " + std::to_string(at) +
                              " is not a list of name=value fields";
        }
        const std::uint8_t op = opOf(fields);
        walk.cut_topic.clear();
        if (op == kOpMessage) {
            const auto it = topics.find(fieldValue<std::uint32_t>(fields, "conn"));
            walk.cut_topic = it == topics.end() ? "" : it->second;
        }
        std::uint32_t data_len = 0;
        if (!in.readU32(data_len)) break;
        const std::uint64_t end = in.position() + data_len;
        if (open_chunk) {
            // A record of an uncompressed chunk must end inside it: rosbag reads it from a
            // buffer of the chunk's bytes without a bounds check.
            if (end > data_end && walk.unreadable.empty()) {
                walk.unreadable =
                    "a record at byte " + std::to_string(at) + " runs past the end of its chunk";
            }
            // rosbag reads a message at its index offset, skipping connection records there, so
            // connection records followed by a message are places a read may start too.
            if (op == kOpConnection) pending.push_back(at - data_start);
            if (op == kOpMessage) {
                open_chunk->messages.insert(pending.begin(), pending.end());
                open_chunk->messages.insert(at - data_start);
            }
            if (op != kOpConnection) pending.clear();
        }
        if (op == kOpChunk) {
            BagRecordWalk::Chunk& chunk = walk.chunks[at];
            chunk.compression = fields.count("compression") ? fields.at("compression") : "";
            chunk.size = fieldValue<std::uint32_t>(fields, "size");
            chunk.data_size = data_len;
            last_chunk = &chunk;
            if (chunk.compression == "none" && !open_chunk) {
                open_chunk = &chunk;
                data_start = in.position();
                data_end = end;
                continue;  // its records follow: read them one by one
            }
        }
        if (op == kOpConnection) {
            topics[fieldValue<std::uint32_t>(fields, "conn")] =
                fields.count("topic") ? fields.at("topic") : "";
            // Its data is the connection header, which rosbag parses as a record header.
            if (data_len > walk.file_size - in.position()) break;
            std::string data(data_len, '\0');
            if (!in.read(data.data(), data_len)) break;
            parseHeader(data, well_formed);
            if (!well_formed && walk.unreadable.empty()) {
                walk.unreadable = "the connection header at byte " + std::to_string(at) +
                                  " is not a list of name=value fields";
            }
            continue;  // its data is read
        }
        if (op == kOpBagHeader) walk.index_pos = fieldValue<std::uint64_t>(fields, "index_pos");
        if (op == kOpChunkInfo) {
            walk.chunk_infos.push_back(fieldValue<std::uint64_t>(fields, "chunk_pos"));
        }
        if (op == kOpIndexData && !readIndexData(in, fields, data_len, walk, last_chunk)) break;
        if (op == kOpIndexData) continue;  // its data is read
        walk.cut_in_compressed_chunk = op == kOpChunk;
        if (!in.skip(data_len, walk.file_size)) break;
        walk.cut_in_compressed_chunk = false;
        if (op == kOpMessage) ++walk.complete[walk.cut_topic];
        walk.cut_topic.clear();
    }
    // A bag is complete when it ends after its index; a recording that stopped before writing
    // the index has index_pos 0.
    walk.truncated = !clean_end || walk.index_pos == 0 || walk.index_pos >= walk.file_size;
    return walk;
}

std::string describeTruncation(const BagRecordWalk& walk, const std::string& topic) {
    std::string text = "truncated ROS 1 bag: it ends at byte " + withThousands(walk.file_size);
    const auto count = [&](const std::string& t) {
        const auto it = walk.complete.find(t);
        return it == walk.complete.end() ? std::size_t{0} : it->second;
    };
    if (!walk.cut_topic.empty()) {
        text += ", inside message " + std::to_string(count(walk.cut_topic)) + " of topic " +
                walk.cut_topic;
    } else if (walk.cut_in_compressed_chunk) {
        text += ", inside a compressed chunk";
    } else if (walk.end_in_index) {
        text += ", inside the bag's index (every message is whole)";
    } else {
        text += ", before the bag's index";
    }
    if (!topic.empty()) {
        const std::size_t n = count(topic);
        text += "; topic " + topic + ": " +
                (n == 0   ? std::string("no complete message")
                 : n == 1 ? std::string("message 0 complete")
                          : "messages 0-" + std::to_string(n - 1) + " complete") +
                (walk.cut_topic == topic ? "" : ", later ones lost if there were any");
    } else if (!walk.complete.empty()) {
        std::string list;
        for (const auto& [t, n] : walk.complete) {
            list += (list.empty() ? "" : ", ") + t + " (" + std::to_string(n) + ")";
        }
        text += "; complete messages: " + list;
    }
    return text +
           ". Its index is lost with its end; `rosbag reindex` rebuilds it from the "
           "complete messages";
}

}  // namespace lidarmesh::io_detail
