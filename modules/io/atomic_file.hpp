#pragma once
// A file that appears complete or not at all: the writer fills `path + ".tmp"`, and commit()
// renames it over `path` (rename(2) is atomic within one file system). A crash or an exception
// before commit() leaves the previous `path`, if any, untouched, and the destructor removes the
// temporary, so a result is never left half-written.

#include <fstream>
#include <ostream>
#include <string>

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
    // naming the file if any write failed (e.g. the disk is full) or the rename fails.
    void commit();

  private:
    std::string path_;
    std::string tmp_path_;
    std::ofstream out_;
    bool committed_ = false;
};

}  // namespace lidarmesh
