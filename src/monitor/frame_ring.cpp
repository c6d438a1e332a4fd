#include "monitor/frame_ring.hpp"

#include <algorithm>

namespace windloads::monitor {

std::uint64_t FrameRing::publish(std::string frame) {
    auto f = std::make_shared<const std::string>(std::move(frame));
    std::uint64_t n;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        frames_.push_back(std::move(f));
        if (frames_.size() > capacity_) frames_.pop_front();
        n = ++newest_;
    }
    changed_.notify_all();
    return n;
}

std::vector<std::shared_ptr<const std::string>> FrameRing::wait_after(std::uint64_t after, std::chrono::milliseconds timeout,
                                                                      std::uint64_t& next) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(lock, timeout, [&] { return stopped_ || newest_ > after; });
    std::vector<std::shared_ptr<const std::string>> out;
    next = std::max(after, newest_);
    if (stopped_ || newest_ <= after) return out;
    const std::uint64_t oldest = newest_ - frames_.size() + 1;
    const std::uint64_t from = std::max(after + 1, oldest);
    for (std::uint64_t n = from; n <= newest_; ++n) out.push_back(frames_[static_cast<std::size_t>(n - oldest)]);
    return out;
}

void FrameRing::stop() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopped_ = true;
    }
    changed_.notify_all();
}

bool FrameRing::stopped() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stopped_;
}

std::uint64_t FrameRing::newest() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return newest_;
}

std::size_t FrameRing::size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return frames_.size();
}

}  // namespace windloads::monitor
