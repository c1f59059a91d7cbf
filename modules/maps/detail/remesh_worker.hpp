#pragma once
// The background thread of map: {type: mesh, async: true}. Jobs run one at a time, in order.
// A re-meshing job that is still waiting when a newer one arrives is dropped (only the latest
// window matters for tracking); a fusion job is never dropped, so the global mesh is the one
// the synchronous map builds. At most one fusion job waits: submitting another blocks until
// the worker takes the first, which bounds the memory held by queued window snapshots.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "maps/detail/window_cloud.hpp"

namespace lidarmesh::maps_detail {

struct RemeshJob {
    WindowSnapshot scans;
    bool fuse = false;         // hand the mesh to the fuser afterwards
    std::uint64_t newest = 0;  // the number of scans integrated when the job was made
};

class RemeshWorker {
public:
    using Run = std::function<void(const RemeshJob&)>;
    explicit RemeshWorker(Run run);
    // Finishes the running job, drops the waiting ones.
    ~RemeshWorker();
    RemeshWorker(const RemeshWorker&) = delete;
    RemeshWorker& operator=(const RemeshWorker&) = delete;

    // Rethrows the exception of an earlier failed job, if any.
    void submit(RemeshJob job);
    // Until every submitted job has run; rethrows a failure.
    void wait();

private:
    void loop();
    void rethrowLocked();

    Run run_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<RemeshJob> queue_;
    bool busy_ = false;
    bool stop_ = false;
    std::exception_ptr error_;
    std::thread thread_;
};

}  // namespace lidarmesh::maps_detail
