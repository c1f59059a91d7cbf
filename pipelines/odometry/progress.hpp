#pragma once
// A one-line progress display (frames done, rate, ETA) for long work. It draws only on an
// interactive terminal and never when CI is set, so CI logs and redirected output stay quiet.

#include <chrono>
#include <cstddef>
#include <string>

namespace lidarmesh {

class Progress {
public:
    Progress(std::string label, std::size_t total);
    ~Progress();
    void update(std::size_t done);  // redraws at most a few times a second
    void finish();                  // final line and newline (terminal only)
    static bool enabled();          // stderr is a terminal and CI is unset

private:
    void draw(std::size_t done);
    std::string label_;
    std::size_t total_;
    bool enabled_;
    bool finished_ = false;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace lidarmesh
