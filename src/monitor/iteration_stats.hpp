// The time master's steps and iterations per step, from the Motion samples one section handled
// (every section gets the same sequence; SectionSummaryBuilder counts them): an explicit step
// (iteration 0, the forced-motion node or an explicitly coupled solver) or a held start (-3) is
// one iteration; an implicit step is its trials (1, 2, ...) up to the commit (-1); a rollback
// (-2) drops the trials of the step it interrupts.
#pragma once

#include <array>
#include <cstdint>

namespace windloads::monitor {

class IterationStats {
public:
    static constexpr std::size_t kMaxCounted = 10;  // counts[k-1]: steps of k iterations; the last: 10 or more
    // One Motion sample's step and iteration.
    void motion(long long step, int iteration);
    long long steps() const { return steps_; }            // committed steps
    long long last_step() const { return last_step_; }    // the newest committed (-1: none)
    int last_iterations() const { return last_iterations_; }
    int max_iterations() const { return max_iterations_; }
    long long iterations() const { return iterations_; }  // of the committed steps, in all
    double mean_iterations() const { return steps_ ? static_cast<double>(iterations_) / static_cast<double>(steps_) : 0.0; }
    long long trials() const { return trials_; }          // trial samples (0 for explicit coupling)
    long long rollbacks() const { return rollbacks_; }
    const std::array<long long, kMaxCounted>& counts() const { return counts_; }

private:
    void committed(long long step, int iterations);
    long long steps_ = 0, last_step_ = -1, iterations_ = 0, trials_ = 0, rollbacks_ = 0;
    int last_iterations_ = 0, max_iterations_ = 0;
    long long pending_step_ = -1;
    int pending_ = 0;  // the highest trial of the step being iterated
    std::array<long long, kMaxCounted> counts_{};
};

}  // namespace windloads::monitor
