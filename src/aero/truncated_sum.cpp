#include "windloads/aero/truncated_sum.hpp"

#include <cmath>
#include <stdexcept>

namespace windloads::aero {

TruncatedSumKernel::TruncatedSumKernel(std::vector<IndicialFunction> functions, double step,
                                       double memory_length, KernelEvaluation evaluation)
    : functions_(std::move(functions)), step_(step), evaluation_(evaluation) {
    if (!(std::isfinite(step) && step > 0.0)) {
        throw std::invalid_argument("the thesis scheme needs a finite step ds > 0");
    }
    if (!(std::isfinite(memory_length) && memory_length >= step)) {
        throw std::invalid_argument("the thesis scheme needs a finite memory length s_L >= ds");
    }
    // k_L = floor(s_L / ds) (eq. 6.3); the small tolerance keeps 20 / 0.01 at 2000, not 1999.
    lag_count_ = static_cast<std::size_t>(std::floor(memory_length / step * (1.0 + 1e-12))) + 1;
    if (evaluation_ == KernelEvaluation::tabulated) {
        table_.resize(lag_count_ * functions_.size());
        for (std::size_t m = 0; m < lag_count_; ++m) {
            for (std::size_t f = 0; f < functions_.size(); ++f) {
                table_[m * functions_.size() + f] =
                    functions_[f].derivative(static_cast<double>(m) * step_) * step_;
            }
        }
    }
}

double TruncatedSumKernel::weight(std::size_t f, std::size_t lag) const {
    if (evaluation_ == KernelEvaluation::tabulated) return table_[lag * functions_.size() + f];
    return functions_[f].derivative(static_cast<double>(lag) * step_) * step_;
}

void push_sample(const TruncatedSumKernel& kernel, TruncatedHistory& history, const double* x) {
    const std::size_t nf = kernel.function_count();
    const std::size_t capacity = kernel.lag_count();
    if (history.samples.empty()) history.samples.assign(capacity * nf, 0.0);
    history.newest = history.stored == 0 ? 0 : (history.newest + 1) % capacity;
    for (std::size_t f = 0; f < nf; ++f) history.samples[history.newest * nf + f] = x[f];
    if (history.stored < capacity) ++history.stored;
}

void truncated_responses(const TruncatedSumKernel& kernel, const TruncatedHistory& history,
                         double* out) {
    const std::size_t nf = kernel.function_count();
    const std::size_t capacity = kernel.lag_count();
    for (std::size_t f = 0; f < nf; ++f) {
        out[f] = history.stored == 0
                     ? 0.0
                     : kernel.function(f).initial_value() * history.samples[history.newest * nf + f];
    }
    for (std::size_t m = 0; m < history.stored; ++m) {
        const std::size_t slot = (history.newest + capacity - m) % capacity;
        const double* x = &history.samples[slot * nf];
        if (kernel.evaluation() == KernelEvaluation::tabulated) {
            const double* w = kernel.tabulated_row(m);
            for (std::size_t f = 0; f < nf; ++f) out[f] += w[f] * x[f];
        } else {
            for (std::size_t f = 0; f < nf; ++f) out[f] += kernel.weight(f, m) * x[f];
        }
    }
}

}  // namespace windloads::aero
