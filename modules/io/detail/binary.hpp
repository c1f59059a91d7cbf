#pragma once
// Little-endian binary records. The raw formats read and written here (KITTI .bin, the
// simulator's sidecars, binary_little_endian PLY) are little-endian, so on a little-endian host
// a value is its bytes; a big-endian host is refused at compile time rather than misread.

#include <cstddef>
#include <cstring>
#include <ostream>
#include <string>
#include <type_traits>

namespace lidarmesh::io_detail {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "lidarmesh io reads and writes little-endian files by memcpy");

template <class T>
T loadLittleEndian(const char* bytes) {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
}

// Collects records in memory and hands them to the stream in large blocks, so writing a
// million vertices is not a million ostream::write calls.
class BinaryWriter {
  public:
    explicit BinaryWriter(std::ostream& out) : out_(out) {}
    ~BinaryWriter() { flush(); }

    template <class T>
    void put(T value) {
        static_assert(std::is_trivially_copyable_v<T>);
        const std::size_t at = buffer_.size();
        buffer_.resize(at + sizeof(T));
        std::memcpy(&buffer_[at], &value, sizeof(T));
        if (buffer_.size() >= kBlockBytes) flush();
    }
    void flush() {
        out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
        buffer_.clear();
    }

  private:
    static constexpr std::size_t kBlockBytes = 1 << 20;
    std::ostream& out_;
    std::string buffer_;
};

}  // namespace lidarmesh::io_detail
