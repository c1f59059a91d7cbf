#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

#include "core/error.hpp"

namespace lidarmesh {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_path_(path_ + ".tmp") {
    out_.open(tmp_path_, std::ios::binary | std::ios::trunc);
    if (!out_) {
        throw DataError(path_ + ": cannot create " + tmp_path_ + ": " + std::strerror(errno));
    }
}

AtomicFile::~AtomicFile() {
    if (committed_) return;
    out_.close();
    std::remove(tmp_path_.c_str());
}

void AtomicFile::commit() {
    out_.flush();
    const bool written = static_cast<bool>(out_);
    out_.close();
    if (!written || out_.fail()) {
        throw DataError(path_ + ": writing failed (disk full or file system error)");
    }
    if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
        throw DataError(path_ + ": cannot rename " + tmp_path_ + " to it: " + std::strerror(errno));
    }
    committed_ = true;
}

}  // namespace lidarmesh
