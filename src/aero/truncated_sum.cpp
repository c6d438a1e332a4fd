#include "windloads/aero/truncated_sum.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace windloads::aero {

namespace {
constexpr std::size_t kTerms = static_cast<std::size_t>(kMaxExponentialTerms);
double shift(ThesisPairing pairing) { return pairing == ThesisPairing::program ? 1.0 : 0.0; }
}  // namespace

TruncatedSumKernel::TruncatedSumKernel(std::vector<IndicialFunction> functions, double step,
                                       double memory_length, KernelEvaluation evaluation, ThesisPairing pairing)
    : functions_(std::move(functions)), step_(step), evaluation_(evaluation), pairing_(pairing) {
    if (!(std::isfinite(step) && step > 0.0)) {
        throw std::invalid_argument("the thesis scheme needs a finite step ds > 0");
    }
    if (!(memory_length >= step)) {  // also rejects NaN
        throw std::invalid_argument("the thesis scheme needs a memory length s_L >= ds (or infinite)");
    }
    const double c = shift(pairing_);
    if (std::isinf(memory_length)) {
        whole_history_ = true;
        decay_.assign(functions_.size() * kTerms, 0.0);
        gain_.assign(functions_.size() * kTerms, 0.0);
        for (std::size_t f = 0; f < functions_.size(); ++f) {
            for (int j = 0; j < functions_[f].term_count(); ++j) {
                const auto& t = functions_[f].term(j);
                decay_[f * kTerms + static_cast<std::size_t>(j)] = std::exp(-t.b * step_);
                gain_[f * kTerms + static_cast<std::size_t>(j)] = t.a * t.b * std::exp(-t.b * c * step_) * step_;
            }
        }
        return;
    }
    // N = s_L / ds (the program's file length) or k_L + 1 = floor(s_L / ds) + 1 samples (eq. 6.3);
    // the small tolerance keeps 20 / 0.01 at 2000, not 1999.
    const auto n = static_cast<std::size_t>(std::floor(memory_length / step * (1.0 + 1e-12)));
    lag_count_ = pairing_ == ThesisPairing::program ? n : n + 1;
    if (evaluation_ == KernelEvaluation::tabulated) {
        table_.resize(lag_count_ * functions_.size());
        for (std::size_t m = 0; m < lag_count_; ++m) {
            for (std::size_t f = 0; f < functions_.size(); ++f) {
                table_[m * functions_.size() + f] = functions_[f].derivative((static_cast<double>(m) + c) * step_) * step_;
            }
        }
    }
}

double TruncatedSumKernel::weight(std::size_t f, std::size_t lag) const {
    if (evaluation_ == KernelEvaluation::tabulated && !whole_history_) return table_[lag * functions_.size() + f];
    return functions_[f].derivative((static_cast<double>(lag) + shift(pairing_)) * step_) * step_;
}

void push_sample(const TruncatedSumKernel& kernel, TruncatedHistory& history, const double* x) {
    const std::size_t nf = kernel.function_count();
    if (kernel.whole_history()) {
        if (history.sums.empty()) history.sums.assign(nf * kTerms, 0.0);
        for (std::size_t i = 0; i < history.sums.size(); ++i) {
            history.sums[i] = kernel.term_decay()[i] * history.sums[i] + kernel.term_gain()[i] * x[i / kTerms];
        }
        history.stored = 1;
        history.samples.assign(x, x + nf);  // the newest sample, for the Phi(0) x_n term
        return;
    }
    const std::size_t capacity = kernel.lag_count();
    if (history.samples.empty()) history.samples.assign(capacity * nf, 0.0);
    history.newest = history.stored == 0 ? 0 : (history.newest + 1) % capacity;
    for (std::size_t f = 0; f < nf; ++f) history.samples[history.newest * nf + f] = x[f];
    if (history.stored < capacity) ++history.stored;
}

void fill_steady(const TruncatedSumKernel& kernel, TruncatedHistory& history, const double* x) {
    if (!kernel.whole_history()) {
        for (std::size_t i = 0; i < kernel.lag_count(); ++i) push_sample(kernel, history, x);
        return;
    }
    // The running sum of a sample held since ever: gain x / (1 - decay) (a b = 0 for b = 0).
    const std::size_t nf = kernel.function_count();
    history.sums.assign(nf * kTerms, 0.0);
    for (std::size_t i = 0; i < history.sums.size(); ++i) {
        if (kernel.term_gain()[i] != 0.0) history.sums[i] = kernel.term_gain()[i] * x[i / kTerms] / (1.0 - kernel.term_decay()[i]);
    }
    history.stored = 1;
    history.samples.assign(x, x + nf);
}

void truncated_responses(const TruncatedSumKernel& kernel, const TruncatedHistory& history,
                         double* out) {
    const std::size_t nf = kernel.function_count();
    const std::size_t newest = kernel.whole_history() ? 0 : history.newest;
    for (std::size_t f = 0; f < nf; ++f) {
        out[f] = history.stored == 0 ? 0.0 : kernel.function(f).initial_value() * history.samples[newest * nf + f];
    }
    if (kernel.whole_history()) {
        for (std::size_t i = 0; i < history.sums.size(); ++i) out[i / kTerms] += history.sums[i];
        return;
    }
    const std::size_t capacity = kernel.lag_count();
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
