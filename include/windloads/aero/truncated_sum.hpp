// The thesis' memory scheme, kept as a reference implementation (thesis eq. 6.3, section VI.c):
//
//     (Phi ⊛ x)(s_n) ≈ Phi(0) x_n + sum_{m=0..N} Phi'(m ds) x_{n-m} ds,    N = floor(s_L / ds)
//
// a left-rectangle sum over the last N + 1 samples at a fixed step ds.  It truncates the memory at
// s_L (Akashi's b = 0.008 term keeps 85% of its weight beyond s_L = 20) and costs O(N) per step
// and function.  Used to measure error and speed against the exact scheme (exact_memory.hpp).
#pragma once

#include <cstddef>
#include <vector>

#include "windloads/aero/indicial_function.hpp"

namespace windloads::aero {

enum class KernelEvaluation {
    on_the_fly,  // Phi'(m ds) from the exponential formula at every lag of every step, as the thesis did
    tabulated,   // Phi'(m ds) ds computed once; bit-identical results, fewer exponentials
};

// The sampled kernels Phi_f'(m ds) ds of several functions sharing one sample history.
class TruncatedSumKernel {
public:
    TruncatedSumKernel() = default;
    // Throws std::invalid_argument for a non-positive or non-finite step or memory length.
    TruncatedSumKernel(std::vector<IndicialFunction> functions, double step, double memory_length,
                       KernelEvaluation evaluation);

    std::size_t function_count() const { return functions_.size(); }
    std::size_t lag_count() const { return lag_count_; }  // N + 1
    double step() const { return step_; }
    const IndicialFunction& function(std::size_t f) const { return functions_[f]; }
    KernelEvaluation evaluation() const { return evaluation_; }
    // Phi_f'(m ds) ds; table look-up or formula, the same expression either way.
    double weight(std::size_t f, std::size_t lag) const;
    const double* tabulated_row(std::size_t lag) const { return &table_[lag * functions_.size()]; }

private:
    std::vector<IndicialFunction> functions_;
    double step_ = 0.0;
    std::size_t lag_count_ = 0;
    KernelEvaluation evaluation_ = KernelEvaluation::tabulated;
    std::vector<double> table_;  // [lag][function]
};

// The last N + 1 input samples of every function, newest first when read by lag.
struct TruncatedHistory {
    std::vector<double> samples;  // ring buffer [slot][function]; empty until the first push
    std::size_t newest = 0;       // slot of the newest sample
    std::size_t stored = 0;       // samples held, at most lag_count
};

// Appends one sample (function_count values) to the history.
void push_sample(const TruncatedSumKernel& kernel, TruncatedHistory& history, const double* x);

// Writes the eq. 6.3 response of every function for the history's newest sample into out.
void truncated_responses(const TruncatedSumKernel& kernel, const TruncatedHistory& history,
                         double* out);

}  // namespace windloads::aero
