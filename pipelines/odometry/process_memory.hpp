#pragma once
// The run's own memory as the operating system counts it, beside what the map says it holds
// (memory.csv): what a user sizing a machine for a long drive needs.

#include <cstddef>

namespace lidarmesh {

// Resident set size now (Linux /proc/self/statm), in bytes; 0 where unavailable.
std::size_t currentRssBytes();
// The largest resident set size of this process image so far (VmHWM of /proc/self/status,
// which execve resets), in bytes; 0 where unavailable.
std::size_t peakRssBytes();

}  // namespace lidarmesh
