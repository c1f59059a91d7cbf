#include "pipelines/odometry/progress.hpp"

#include <unistd.h>
#include <cstdio>
#include <cstdlib>

namespace lidarmesh {

bool Progress::enabled() {
    const char* ci = std::getenv("CI");
    return isatty(fileno(stderr)) && !(ci && *ci);
}

Progress::Progress(std::string label, std::size_t total)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled()),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
    if (!finished_) finish();
}

void Progress::update(std::size_t done) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_draw_ < std::chrono::milliseconds(200) && done < total_) return;
    last_draw_ = now;
    draw(done);
}

void Progress::finish() {
    if (finished_) return;
    finished_ = true;
    if (enabled_) std::fprintf(stderr, "\n");
}

void Progress::draw(std::size_t done) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
    const double eta = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
    std::fprintf(stderr, "\r%s: %zu/%zu frames  %.1f Hz  ETA %.0f s   ", label_.c_str(), done,
                 total_, rate, eta);
    std::fflush(stderr);
}

}  // namespace lidarmesh
