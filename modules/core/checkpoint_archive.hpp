#pragma once
// The binary archive of a run's checkpoint (lidarmesh run --checkpoint-every K, --resume): a
// flat little-endian byte string of tagged sections, read back in the order it was written.
//
//   file: "LMCKPT" 0 0 | u32 format version | u64 payload bytes | payload | u64 FNV-1a(payload)
//   payload: sections, each u32 tag length, tag, then the section's values
//
// Every read is length-checked, the payload's size and checksum are checked before the first
// value is read, and a section tag that is not the one expected names both: a truncated,
// corrupt or foreign checkpoint is one DataError naming the file and what was wrong, never
// undefined behaviour. Doubles and floats are stored as their bit patterns: exact.

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/scan.hpp"
#include "core/se3.hpp"

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "checkpoint_archive: the archive is written in the host's byte order, little-endian only"
#endif

namespace lidarmesh {

namespace checkpoint_detail {
// Stored as its bytes: trivially copyable types, and fixed-size Eigen matrices of numbers
// (a plain array, though Eigen declares its own copy constructor).
template <class T>
struct Bitwise : std::is_trivially_copyable<T> {};
template <class S, int R, int C, int O, int MR, int MC>
struct Bitwise<Eigen::Matrix<S, R, C, O, MR, MC>>
    : std::integral_constant<bool, (R > 0 && C > 0 && std::is_arithmetic<S>::value)> {};
}  // namespace checkpoint_detail

class CheckpointWriter {
public:
    static constexpr std::uint32_t kFormatVersion = 1;

    // Starts a section; the reader must ask for the same tag at the same place.
    void section(const std::string& tag);
    template <class T>
    void pod(const T& v) {
        static_assert(checkpoint_detail::Bitwise<T>::value, "pod(): trivially copyable only");
        bytes(&v, sizeof(T));
    }
    void u64(std::uint64_t v) { pod(v); }
    void f64(double v) { pod(v); }
    void boolean(bool v) { pod(static_cast<std::uint8_t>(v ? 1 : 0)); }
    void string(const std::string& s);
    // A vector of trivially copyable values (Eigen fixed-size vectors included), count first.
    template <class T, class A>
    void podVector(const std::vector<T, A>& v) {
        static_assert(checkpoint_detail::Bitwise<T>::value, "podVector(): trivially copyable");
        u64(v.size());
        bytes(v.data(), v.size() * sizeof(T));
    }
    void se3(const SE3& pose);
    void scan(const Scan& scan);
    void bytes(const void* data, std::size_t n);

    // The whole file: header, payload, checksum.
    std::string file() const;
    std::size_t size() const { return payload_.size(); }

private:
    std::string payload_;
};

class CheckpointReader {
public:
    // Checks the header, size and checksum of `file` (the bytes of `name`); DataError naming
    // `name` otherwise.
    CheckpointReader(std::string file, std::string name);

    // Reads a section tag; DataError unless it is `tag`.
    void section(const std::string& tag);
    template <class T>
    T pod() {
        static_assert(checkpoint_detail::Bitwise<T>::value, "pod(): trivially copyable only");
        T v;
        bytes(&v, sizeof(T));
        return v;
    }
    std::uint64_t u64() { return pod<std::uint64_t>(); }
    double f64() { return pod<double>(); }
    bool boolean();
    std::string string();
    template <class T, class A = std::allocator<T>>
    std::vector<T, A> podVector() {
        static_assert(checkpoint_detail::Bitwise<T>::value, "podVector(): trivially copyable");
        const std::uint64_t n = count(sizeof(T));
        std::vector<T, A> v(n);
        bytes(v.data(), n * sizeof(T));
        return v;
    }
    // A count of elements of `element_bytes` each that must fit in what is left.
    std::uint64_t count(std::size_t element_bytes);
    SE3 se3();
    Scan scan();
    void bytes(void* out, std::size_t n);
    // DataError naming the checkpoint, the current section and `what`.
    [[noreturn]] void fail(const std::string& what) const;
    bool atEnd() const { return offset_ == end_; }
    const std::string& name() const { return name_; }

private:
    std::string file_;
    std::string name_;
    std::string section_ = "(header)";
    std::size_t offset_ = 0, end_ = 0;
};

}  // namespace lidarmesh
