#include "core/checkpoint_archive.hpp"

#include "core/error.hpp"

namespace lidarmesh {

namespace {

constexpr char kMagic[8] = {'L', 'M', 'C', 'K', 'P', 'T', 0, 0};
constexpr std::size_t kHeader = sizeof(kMagic) + sizeof(std::uint32_t) + sizeof(std::uint64_t);

std::uint64_t fnv1a(const char* data, std::size_t n) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (std::size_t i = 0; i < n; ++i) {
        h ^= static_cast<unsigned char>(data[i]);
        h *= 0x100000001b3ull;
    }
    return h;
}

template <class T>
void append(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

}  // namespace

void CheckpointWriter::bytes(const void* data, std::size_t n) {
    payload_.append(static_cast<const char*>(data), n);
}

void CheckpointWriter::section(const std::string& tag) { string(tag); }

void CheckpointWriter::string(const std::string& s) {
    u64(s.size());
    bytes(s.data(), s.size());
}

void CheckpointWriter::se3(const SE3& pose) {
    pod(pose.rotation());
    pod(pose.translation());
}

void CheckpointWriter::scan(const Scan& s) {
    podVector(s.points);
    podVector(s.normals);
    podVector(s.times);
    podVector(s.intensities);
    podVector(s.pixels);
    pod(s.width);
    pod(s.height);
    pod(s.origin);
    f64(s.stamp);
    u64(s.non_finite_dropped);
}

std::string CheckpointWriter::file() const {
    std::string out(kMagic, sizeof(kMagic));
    append(out, kFormatVersion);
    append(out, static_cast<std::uint64_t>(payload_.size()));
    out += payload_;
    append(out, fnv1a(payload_.data(), payload_.size()));
    return out;
}

CheckpointReader::CheckpointReader(std::string file, std::string name)
    : file_(std::move(file)), name_(std::move(name)) {
    if (file_.size() < kHeader || std::memcmp(file_.data(), kMagic, sizeof(kMagic)) != 0) {
        fail("not a lidarmesh checkpoint (no LMCKPT header)");
    }
    std::uint32_t version = 0;
    std::uint64_t payload = 0;
    std::memcpy(&version, file_.data() + sizeof(kMagic), sizeof(version));
    std::memcpy(&payload, file_.data() + sizeof(kMagic) + sizeof(version), sizeof(payload));
    if (version != CheckpointWriter::kFormatVersion) {
        fail("format version " + std::to_string(version) + ", this lidarmesh reads " +
             std::to_string(CheckpointWriter::kFormatVersion));
    }
    if (file_.size() != kHeader + payload + sizeof(std::uint64_t)) {
        fail("truncated or padded: " + std::to_string(file_.size()) + " bytes, the header says " +
             std::to_string(kHeader + payload + sizeof(std::uint64_t)));
    }
    std::uint64_t checksum = 0;
    std::memcpy(&checksum, file_.data() + kHeader + payload, sizeof(checksum));
    if (checksum != fnv1a(file_.data() + kHeader, payload)) fail("checksum mismatch (corrupt)");
    offset_ = kHeader;
    end_ = kHeader + payload;
}

void CheckpointReader::fail(const std::string& what) const {
    throw DataError(name_ + ": checkpoint section '" + section_ + "': " + what +
                    "; delete the checkpoint folder and run without --resume");
}

void CheckpointReader::bytes(void* out, std::size_t n) {
    if (n > end_ - offset_) {
        fail("truncated: " + std::to_string(n) + " bytes wanted, " +
             std::to_string(end_ - offset_) + " left");
    }
    if (n > 0) std::memcpy(out, file_.data() + offset_, n);
    offset_ += n;
}

std::uint64_t CheckpointReader::count(std::size_t element_bytes) {
    const std::uint64_t n = u64();
    if (element_bytes > 0 && n > (end_ - offset_) / element_bytes) {
        fail("a count of " + std::to_string(n) + " elements exceeds the bytes left");
    }
    return n;
}

bool CheckpointReader::boolean() {
    const auto v = pod<std::uint8_t>();
    if (v > 1) fail("a boolean of value " + std::to_string(v));
    return v == 1;
}

std::string CheckpointReader::string() {
    const std::uint64_t n = count(1);
    std::string s(n, '\0');
    bytes(s.data(), n);
    return s;
}

void CheckpointReader::section(const std::string& tag) {
    const std::string found = string();
    if (found != tag) fail("expected section '" + tag + "', found '" + found + "'");
    section_ = tag;
}

SE3 CheckpointReader::se3() {
    const auto R = pod<Eigen::Matrix3d>();
    const auto t = pod<Eigen::Vector3d>();
    return SE3(R, t);
}

Scan CheckpointReader::scan() {
    Scan s;
    s.points = podVector<Eigen::Vector3d>();
    s.normals = podVector<Eigen::Vector3d>();
    s.times = podVector<double>();
    s.intensities = podVector<float>();
    s.pixels = podVector<int>();
    s.width = pod<int>();
    s.height = pod<int>();
    s.origin = pod<Eigen::Vector3d>();
    s.stamp = f64();
    s.non_finite_dropped = u64();
    return s;
}

}  // namespace lidarmesh
