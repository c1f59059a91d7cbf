#include "io/detail/ply_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "core/error.hpp"
#include "io/detail/files.hpp"
#include "io/detail/ply_header.hpp"

namespace lidarmesh::io_detail {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw DataError(path + ": " + what);
}

class BinaryCursor {
public:
    BinaryCursor(const std::string& bytes, std::size_t at, bool swap)
        : bytes_(bytes), at_(at), swap_(swap) {}
    // False at the end of the data.
    bool next(PlyType type, double& value) {
        const std::size_t n = plySizeOf(type);
        if (at_ + n > bytes_.size()) return false;
        char buf[8];
        std::copy_n(bytes_.data() + at_, n, buf);
        if (swap_) std::reverse(buf, buf + n);
        at_ += n;
        value = plyDecode(type, buf);
        return true;
    }
    void beginItem(const PlyElement& /*element*/) {}
    void endItem() {}
    std::size_t remaining() const { return bytes_.size() - at_; }
    // The fewest bytes a value of `type` takes.
    static std::size_t minBytes(PlyType type) { return plySizeOf(type); }

private:
    const std::string& bytes_;
    std::size_t at_;
    bool swap_;
};

// An ASCII body holds one item a line (the PLY format): an item's values may not run on to
// the next line, nor a line hold more values than its item (read as one stream, a line with
// one number too many shifted every later point).
class AsciiCursor {
public:
    AsciiCursor(const std::string& path, const std::string& bytes, std::size_t at, int line)
        : path_(path), bytes_(bytes), at_(at), line_(line) {}
    // An item of `element` starts: on the next line that is not blank.
    void beginItem(const PlyElement& element) {
        element_ = &element;
        while (at_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[at_]))) {
            if (bytes_[at_++] == '\n') ++line_;
        }
    }
    // False at the end of the data; a token that is not a number, or the end of the item's
    // line, is a DataError.
    bool next(PlyType /*type*/, double& value) {
        skipBlanks();
        if (at_ == bytes_.size()) return false;
        if (bytes_[at_] == '\n') {
            fail(path_ + ":" + std::to_string(line_),
                 "the line ends before the values of a '" + element_->name + "' item (" +
                     properties() + "); an ASCII PLY holds one item a line");
        }
        std::size_t end = at_;
        while (end < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[end]))) {
            ++end;
        }
        const auto [ptr, ec] = std::from_chars(bytes_.data() + at_, bytes_.data() + end, value);
        if (ec != std::errc() || ptr != bytes_.data() + end) {
            fail(path_ + ":" + std::to_string(line_),
                 "'" + bytes_.substr(at_, std::min<std::size_t>(end - at_, 40)) +
                     "' is not a number");
        }
        at_ = end;
        return true;
    }
    // The item's line must end here.
    void endItem() {
        skipBlanks();
        if (at_ < bytes_.size() && bytes_[at_] != '\n') {
            fail(path_ + ":" + std::to_string(line_), "more values than its '" + element_->name +
                                                          "' item holds (" + properties() +
                                                          "); an ASCII PLY holds one item a line");
        }
    }
    std::size_t remaining() const { return bytes_.size() - at_; }
    // The fewest bytes a value takes: one character and a separator.
    static std::size_t minBytes(PlyType) { return 2; }

private:
    void skipBlanks() {
        while (at_ < bytes_.size() && bytes_[at_] != '\n' &&
               std::isspace(static_cast<unsigned char>(bytes_[at_]))) {
            ++at_;
        }
    }
    std::string properties() const {
        std::string names;
        for (const PlyProperty& p : element_->properties) {
            names += (names.empty() ? "" : " ") + p.name + (p.is_list ? " (a list)" : "");
        }
        return names;
    }

    const std::string& path_;
    const std::string& bytes_;
    std::size_t at_;
    int line_;
    const PlyElement* element_ = nullptr;
};

[[noreturn]] void truncated(const std::string& path, const PlyElement& element, std::size_t i) {
    fail(path, "the file ends inside element '" + element.name + "' (item " + std::to_string(i) +
                   " of " + withThousands(element.count) + "); it is truncated");
}

template <class Cursor>
void readElement(const std::string& path, Cursor& cursor, PlyElement& element) {
    const std::size_t n_props = element.properties.size();
    std::vector<std::vector<double>*> columns(n_props, nullptr);
    std::vector<PlyList*> lists(n_props, nullptr);
    for (std::size_t k = 0; k < n_props; ++k) {
        const PlyProperty& p = element.properties[k];
        if (p.is_list) {
            lists[k] = &element.lists[p.name];
            lists[k]->offsets.reserve(element.count + 1);
            lists[k]->offsets.push_back(0);
        } else {
            columns[k] = &element.scalars[p.name];
            columns[k]->reserve(element.count);
        }
    }
    double value = 0.0;
    for (std::size_t i = 0; i < element.count; ++i) {
        cursor.beginItem(element);
        for (std::size_t k = 0; k < n_props; ++k) {
            const PlyProperty& p = element.properties[k];
            if (!p.is_list) {
                if (!cursor.next(p.type, value)) truncated(path, element, i);
                columns[k]->push_back(value);
                continue;
            }
            double length = 0.0;
            if (!cursor.next(p.count_type, length)) truncated(path, element, i);
            if (length < 0.0 || length != std::floor(length)) {
                fail(path, "element '" + element.name + "' item " + std::to_string(i) +
                               ": invalid list length for '" + p.name + "'");
            }
            for (double j = 0; j < length; ++j) {
                if (!cursor.next(p.type, value)) truncated(path, element, i);
                lists[k]->values.push_back(value);
            }
            lists[k]->offsets.push_back(lists[k]->values.size());
        }
        cursor.endItem();
    }
}

template <class Cursor>
void readBody(const std::string& path, Cursor& cursor, std::vector<PlyElement>& elements) {
    for (PlyElement& element : elements) {
        if (element.properties.empty()) continue;
        // Every item takes at least its scalars and list counts (ASCII: a character and a
        // separator each), so a larger count than the rest of the file holds can only be a bad
        // header; this also keeps the reserve() in readElement bounded by the file size.
        std::size_t item_bytes = 0;
        for (const PlyProperty& p : element.properties) {
            item_bytes += Cursor::minBytes(p.is_list ? p.count_type : p.type);
        }
        // + 1: the last ASCII value needs no separator.
        const std::size_t room = (cursor.remaining() + 1) / item_bytes;
        if (element.count > room) {
            fail(path, "the header declares " + withThousands(element.count) + " '" + element.name +
                           "' items but the " + withThousands(cursor.remaining()) +
                           " bytes left hold at most " + withThousands(room) +
                           "; the file is truncated or its header is wrong");
        }
        readElement(path, cursor, element);
    }
}

}  // namespace

const PlyElement* PlyData::find(const std::string& name) const {
    for (const auto& e : elements) {
        if (e.name == name) return &e;
    }
    return nullptr;
}

PlyData readPlyData(const std::string& path) { return parsePlyData(readFileBytes(path), path); }

PlyData parsePlyData(const std::string& bytes, const std::string& path) {
    PlyHeader header = parsePlyHeader(path, bytes);
    if (header.format == PlyFormat::Ascii) {
        const auto header_lines =
            std::count(bytes.begin(), bytes.begin() + header.body_offset, '\n');
        AsciiCursor cursor(path, bytes, header.body_offset, static_cast<int>(header_lines) + 1);
        readBody(path, cursor, header.elements);
    } else {
        BinaryCursor cursor(bytes, header.body_offset, header.format == PlyFormat::BinaryBigEndian);
        readBody(path, cursor, header.elements);
    }
    return PlyData{std::move(header.elements)};
}

}  // namespace lidarmesh::io_detail
