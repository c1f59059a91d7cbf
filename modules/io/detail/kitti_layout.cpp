#include "io/detail/kitti_layout.hpp"

#include <cstdio>
#include <fstream>

#include "core/error.hpp"

namespace lidarmesh::io_detail::kitti {

std::string frameName(std::size_t index) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06zu", index);
    return name;
}

std::filesystem::path sidecar(const std::filesystem::path& dir, const char* subfolder,
                              const std::string& stem) {
    return dir / subfolder / (stem + ".bin");
}

std::optional<ImageSize> readImageSize(const std::filesystem::path& dir) {
    const std::filesystem::path path = dir / kImageSize;
    if (!std::filesystem::exists(path)) return std::nullopt;
    std::ifstream in(path);
    ImageSize size;
    std::string extra;
    if (!(in >> size.width >> size.height) || size.width <= 0 || size.height <= 0 ||
        (in >> extra)) {
        throw DataError(path.string() +
                        ": expected \"W H\", two positive integers (the image "
                        "width and height in pixels)");
    }
    return size;
}

}  // namespace lidarmesh::io_detail::kitti
