#include "io/write_error.hpp"

#include <cerrno>
#include <cstring>

namespace lidarmesh {

std::string writeErrorMessage(const std::string& path, const std::string& what, int err) {
    std::string text = path + ": cannot " + what + ": ";
    if (err == 0) return text + "the file system reported an error";
    text += std::strerror(err);
    switch (err) {
        case ENOSPC:
        case EDQUOT:
            return text + " (the disk is full: free space there or give another --out)";
        case EFBIG:
            return text + " (over the file size limit, see `ulimit -f`)";
        case EROFS:
        case EACCES:
        case EPERM:
            return text + " (the folder is read-only or protected: give another --out)";
        default:
            return text;
    }
}

}  // namespace lidarmesh
