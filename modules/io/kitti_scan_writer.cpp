// writeKittiScan: the simulator's output, in the layout KittiSequence reads (kitti_layout.hpp).
#include <cstdint>
#include <filesystem>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/detail/binary.hpp"
#include "io/detail/files.hpp"
#include "io/detail/kitti_layout.hpp"
#include "io/kitti_sequence.hpp"
#include "io/scan_file.hpp"

namespace lidarmesh {

namespace fs = std::filesystem;
namespace kitti = io_detail::kitti;

namespace {

void checkPerPoint(const std::string& what, std::size_t values, const Scan& scan,
                   const fs::path& target) {
    if (values == 0 || values == scan.size()) return;
    throw DataError(target.string() + ": the scan has " + std::to_string(values) + " " + what +
                    " for " + std::to_string(scan.size()) +
                    " points; expected none or one per "
                    "point");
}

template <class T, class Values>
void writeSidecar(const fs::path& path, const Values& values) {
    io_detail::createDirectories(path.parent_path().string());
    AtomicFile file(path.string());
    {
        io_detail::BinaryWriter out(file.stream());
        for (const auto v : values) out.put(static_cast<T>(v));
    }
    file.commit();
}

// image_size.txt is written by the first organised scan; later ones must match it.
void writeImageSize(const fs::path& dir, const Scan& scan) {
    if (const auto existing = kitti::readImageSize(dir)) {
        if (existing->width == scan.width && existing->height == scan.height) return;
        throw DataError((dir / kitti::kImageSize).string() + ": the sequence is " +
                        std::to_string(existing->width) + " x " + std::to_string(existing->height) +
                        " pixels, the new scan " + std::to_string(scan.width) + " x " +
                        std::to_string(scan.height));
    }
    AtomicFile file((dir / kitti::kImageSize).string());
    file.stream() << scan.width << ' ' << scan.height << '\n';
    file.commit();
}

}  // namespace

void writeKittiScan(const std::string& sequence_dir, std::size_t index, const Scan& scan) {
    const fs::path dir(sequence_dir);
    const std::string stem = kitti::frameName(index);
    const fs::path velodyne = dir / kitti::kVelodyne / (stem + ".bin");
    const fs::path times = kitti::sidecar(dir, kitti::kTimestamps, stem);
    const fs::path pixels = kitti::sidecar(dir, kitti::kPixels, stem);
    checkPerPoint("times", scan.times.size(), scan, velodyne);
    checkPerPoint("pixels", scan.pixels.size(), scan, velodyne);
    if (!scan.pixels.empty() && !scan.isOrganised()) {
        throw DataError(velodyne.string() + ": the scan has pixel indices but no image size (" +
                        std::to_string(scan.width) + " x " + std::to_string(scan.height) + ")");
    }

    io_detail::createDirectories(velodyne.parent_path().string());
    writeKittiBin(velodyne.string(), scan);
    if (scan.hasTimes()) {
        writeSidecar<float>(times, scan.times);
    } else {
        io_detail::removeIfExists(times.string());
    }
    if (scan.isOrganised()) {
        writeImageSize(dir, scan);
        writeSidecar<std::int32_t>(pixels, scan.pixels);
    } else {
        io_detail::removeIfExists(pixels.string());
    }
}

}  // namespace lidarmesh
