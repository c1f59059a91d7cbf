#include "pipelines/odometry/process_memory.hpp"

#include <unistd.h>

#include <fstream>
#include <string>

namespace lidarmesh {

std::size_t currentRssBytes() {
    std::ifstream statm("/proc/self/statm");
    std::size_t pages_total = 0, pages_resident = 0;
    if (!(statm >> pages_total >> pages_resident)) return 0;
    return pages_resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

std::size_t peakRssBytes() {
    // VmHWM, not getrusage's ru_maxrss: Linux carries ru_maxrss across fork and execve (the
    // larger of the parent's and the new image's high-water marks), so a run started by a
    // larger process (lidarmesh experiment --backend local) would report that process's
    // peak as its own. VmHWM belongs to the address space, which execve replaces.
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == "VmHWM:") {
            std::size_t kilobytes = 0;
            if (status >> kilobytes) return kilobytes * 1024;
            return 0;
        }
        status.ignore(4096, '\n');
    }
    return 0;
}

}  // namespace lidarmesh
