// The frames the monitor streams, shared between the thread that makes them (about 30 a second)
// and the HTTP threads that send them: the newest `capacity` frames, numbered 1, 2, ...  A page
// that connects is sent every frame the ring holds (its history), then each new one; a client
// that falls further behind than the ring skips what it missed (memory stays bounded whatever a
// client does).  Thread-safe.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace windloads::monitor {

class FrameRing {
public:
    explicit FrameRing(std::size_t capacity) : capacity_(capacity) {}
    // Adds a frame; returns its number.
    std::uint64_t publish(std::string frame);
    // The frames after number `after` (all the ring holds when `after` is older than it), waiting
    // up to `timeout` for one; empty after the timeout or once stopped.  `next` becomes the number
    // to pass next time.
    std::vector<std::shared_ptr<const std::string>> wait_after(std::uint64_t after, std::chrono::milliseconds timeout,
                                                               std::uint64_t& next);
    // Wakes every waiter for good (the monitor is stopping).
    void stop();
    bool stopped() const;
    std::uint64_t newest() const;
    std::size_t size() const;

private:
    const std::size_t capacity_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<std::shared_ptr<const std::string>> frames_;
    std::uint64_t newest_ = 0;  // the number of frames_.back()
    bool stopped_ = false;
};

}  // namespace windloads::monitor
