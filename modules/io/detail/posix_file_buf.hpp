#pragma once
// An output stream buffer over a POSIX file descriptor that keeps the errno of its first
// failed write. std::filebuf only sets badbit, and by the time a writer notices, errno has
// long been overwritten, so "the disk is full" (ENOSPC) or "over the file size limit"
// (EFBIG) would be lost from the error message.

#include <streambuf>
#include <string>
#include <vector>

namespace lidarmesh::io_detail {

class PosixFileBuf : public std::streambuf {
public:
    PosixFileBuf() = default;
    PosixFileBuf(const PosixFileBuf&) = delete;
    PosixFileBuf& operator=(const PosixFileBuf&) = delete;
    ~PosixFileBuf() override;

    // Creates or truncates `path` for writing; false with error() set if it cannot.
    bool open(const std::string& path);
    // Writes what is buffered and closes the file; false if any write or the close failed.
    bool close();
    // The errno of the first failure (0 if none).
    int error() const { return error_; }

protected:
    int_type overflow(int_type c) override;
    int sync() override;

private:
    bool drain();
    int fd_ = -1;
    int error_ = 0;
    std::vector<char> buffer_;
};

}  // namespace lidarmesh::io_detail
