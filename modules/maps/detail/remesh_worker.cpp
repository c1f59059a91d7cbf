#include "maps/detail/remesh_worker.hpp"

#include <algorithm>

namespace lidarmesh::maps_detail {

RemeshWorker::RemeshWorker(Run run) : run_(std::move(run)), thread_([this] { loop(); }) {}

RemeshWorker::~RemeshWorker() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
        queue_.clear();
    }
    changed_.notify_all();
    thread_.join();
}

void RemeshWorker::rethrowLocked() {
    if (!error_) return;
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
}

void RemeshWorker::submit(RemeshJob job) {
    std::unique_lock<std::mutex> lock(mutex_);
    rethrowLocked();
    queue_.erase(
        std::remove_if(queue_.begin(), queue_.end(), [](const RemeshJob& j) { return !j.fuse; }),
        queue_.end());
    if (job.fuse) {
        changed_.wait(lock, [this] {
            return error_ || std::none_of(queue_.begin(), queue_.end(),
                                          [](const RemeshJob& j) { return j.fuse; });
        });
        rethrowLocked();
    }
    queue_.push_back(std::move(job));
    lock.unlock();
    changed_.notify_all();
}

void RemeshWorker::wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return error_ || (queue_.empty() && !busy_); });
    rethrowLocked();
}

void RemeshWorker::loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
        changed_.wait(lock, [this] { return stop_ || !queue_.empty(); });
        if (stop_) return;
        RemeshJob job = std::move(queue_.front());
        queue_.pop_front();
        busy_ = true;
        lock.unlock();
        changed_.notify_all();
        std::exception_ptr error;
        try {
            run_(job);
        } catch (...) {
            error = std::current_exception();
        }
        job = RemeshJob{};  // release the snapshot before reporting idle
        lock.lock();
        busy_ = false;
        if (error) {
            error_ = error;
            queue_.clear();
        }
        changed_.notify_all();
    }
}

}  // namespace lidarmesh::maps_detail
