#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <utility>

#include "core/error.hpp"
#include "io/write_error.hpp"

namespace lidarmesh {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_path_(path_ + ".tmp") {
    if (!buf_.open(tmp_path_)) {
        throw DataError(writeErrorMessage(path_, "create " + tmp_path_, buf_.error()));
    }
}

AtomicFile::~AtomicFile() {
    if (committed_) return;
    buf_.close();
    std::remove(tmp_path_.c_str());
}

void AtomicFile::commit() {
    out_.flush();
    if (!buf_.close() || !out_) throw DataError(writeErrorMessage(path_, "write it", buf_.error()));
    if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
        throw DataError(writeErrorMessage(path_, "rename " + tmp_path_ + " to it", errno));
    }
    committed_ = true;
}

void writeTextFile(const std::string& path, const std::string& text) {
    AtomicFile file(path);
    file.stream() << text;
    file.commit();
}

}  // namespace lidarmesh
