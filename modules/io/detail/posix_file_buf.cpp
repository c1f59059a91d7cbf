#include "io/detail/posix_file_buf.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

namespace lidarmesh::io_detail {

namespace {
constexpr std::size_t kBufferBytes = 1 << 16;
}

PosixFileBuf::~PosixFileBuf() { close(); }

bool PosixFileBuf::open(const std::string& path) {
    close();
    error_ = 0;
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) {
        error_ = errno;
        return false;
    }
    buffer_.resize(kBufferBytes);
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return true;
}

bool PosixFileBuf::drain() {
    const char* p = pbase();
    std::size_t left = static_cast<std::size_t>(pptr() - pbase());
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    if (error_ != 0) return false;  // a failed file takes no more bytes
    while (left > 0) {
        const ssize_t n = ::write(fd_, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            error_ = errno;
            return false;
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    return true;
}

PosixFileBuf::int_type PosixFileBuf::overflow(int_type c) {
    if (fd_ < 0 || !drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
        *pptr() = traits_type::to_char_type(c);
        pbump(1);
    }
    return traits_type::not_eof(c);
}

int PosixFileBuf::sync() { return fd_ >= 0 && drain() ? 0 : -1; }

bool PosixFileBuf::close() {
    if (fd_ < 0) return error_ == 0;
    drain();
    if (::close(fd_) != 0 && error_ == 0) error_ = errno;
    fd_ = -1;
    setp(nullptr, nullptr);
    return error_ == 0;
}

}  // namespace lidarmesh::io_detail
