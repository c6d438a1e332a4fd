#include "monitor/iteration_stats.hpp"

#include <algorithm>

#include "windloads.h"

namespace windloads::monitor {

void IterationStats::committed(long long step, int iterations) {
    iterations = std::max(iterations, 1);
    ++steps_;
    last_step_ = step;
    iterations_ += iterations;
    last_iterations_ = iterations;
    max_iterations_ = std::max(max_iterations_, iterations);
    ++counts_[std::min<std::size_t>(static_cast<std::size_t>(iterations), kMaxCounted) - 1];
    pending_ = 0;
    pending_step_ = -1;
}

void IterationStats::motion(long long step, int iteration) {
    if (iteration == windloads_MOTION_EXPLICIT || iteration == windloads_MOTION_HELD_START) {
        committed(step, 1);
    } else if (iteration > 0) {
        ++trials_;
        if (step != pending_step_) pending_ = 0;
        pending_step_ = step;
        pending_ = std::max(pending_, iteration);
    } else if (iteration == windloads_MOTION_COMMIT) {
        committed(step, step == pending_step_ ? pending_ : 1);
    } else if (iteration == windloads_MOTION_ROLLBACK) {
        ++rollbacks_;
        pending_ = 0;
        pending_step_ = -1;
    }
}

}  // namespace windloads::monitor
