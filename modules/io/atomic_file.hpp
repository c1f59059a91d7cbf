#pragma once
// A file that appears complete or not at all: the writer fills `path + ".tmp"`, and commit()
// renames it over `path` (rename(2) is atomic within one file system). A crash or an exception
// before commit() leaves the previous `path`, if any, untouched, and the destructor removes the
// temporary, so a result is never left half-written.

#include <ostream>
#include <string>

#include "io/detail/posix_file_buf.hpp"

namespace lidarmesh {

class AtomicFile {
public:
    // Opens path + ".tmp" for binary writing; DataError naming it if it cannot be created.
    explicit AtomicFile(std::string path);
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;
    // Removes the temporary if commit() was not reached.
    ~AtomicFile();

    std::ostream& stream() { return out_; }
    const std::string& path() const { return path_; }

    // Flushes, closes and renames the temporary to path(). No fsync: this guards against
    // partial files from failed or interrupted writers, not against power loss. DataError
    // naming the file and the system's reason (e.g. ENOSPC, the disk is full) if any write
    // failed or the rename fails.
    void commit();

private:
    std::string path_;
    std::string tmp_path_;
    io_detail::PosixFileBuf buf_;
    std::ostream out_{&buf_};
    bool committed_ = false;
};

// `text` written to `path` through an AtomicFile.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace lidarmesh
