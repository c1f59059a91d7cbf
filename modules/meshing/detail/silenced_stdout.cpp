#include "meshing/detail/silenced_stdout.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <mutex>

namespace lidarmesh::meshing_detail {

namespace {

std::mutex mutex;
int scopes = 0;
int saved_stdout = -1;  // the real stdout while silenced, -1 if it could not be redirected

}  // namespace

SilencedStdout::SilencedStdout() {
    const std::lock_guard<std::mutex> lock(mutex);
    if (scopes++ > 0) return;
    std::cout.flush();
    std::fflush(stdout);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (null < 0) return;  // nothing to redirect to: leave stdout as it is
    saved_stdout = ::dup(STDOUT_FILENO);
    if (saved_stdout >= 0 && ::dup2(null, STDOUT_FILENO) < 0) {
        ::close(saved_stdout);
        saved_stdout = -1;
    }
    ::close(null);
}

SilencedStdout::~SilencedStdout() {
    const std::lock_guard<std::mutex> lock(mutex);
    if (--scopes > 0 || saved_stdout < 0) return;
    std::fflush(stdout);  // what PCL printed goes to /dev/null, not to the restored stream
    ::dup2(saved_stdout, STDOUT_FILENO);
    ::close(saved_stdout);
    saved_stdout = -1;
}

}  // namespace lidarmesh::meshing_detail
