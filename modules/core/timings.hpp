#pragma once
// Per-frame, per-stage wall-clock timings.

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace lidarmesh {

// Seconds per named stage for one frame, in the order the stages ran.
struct FrameTimings {
    std::vector<std::pair<std::string, double>> stages;
    void add(const std::string& stage, double seconds);
    double get(const std::string& stage) const;  // 0 if the stage did not run
    double total() const;
};

// Adds the time from construction to destruction to `timings` under `stage`.
class ScopedTimer {
public:
    ScopedTimer(FrameTimings& timings, std::string stage)
        : timings_(timings), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
    ~ScopedTimer() {
        const auto end = std::chrono::steady_clock::now();
        timings_.add(stage_, std::chrono::duration<double>(end - start_).count());
    }
    ScopedTimer(const ScopedTimer&) = delete;
    ScopedTimer& operator=(const ScopedTimer&) = delete;

private:
    FrameTimings& timings_;
    std::string stage_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace lidarmesh
