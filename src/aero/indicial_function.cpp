#include "windloads/aero/indicial_function.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace windloads::aero {

IndicialFunction::IndicialFunction(const std::vector<ExponentialTerm>& terms) {
    if (terms.empty() || terms.size() > static_cast<std::size_t>(kMaxExponentialTerms)) {
        throw std::invalid_argument("an indicial function needs 1 to 4 exponential terms, got " +
                                    std::to_string(terms.size()));
    }
    for (std::size_t j = 0; j < terms.size(); ++j) {
        const auto& t = terms[j];
        if (!std::isfinite(t.a) || !std::isfinite(t.b)) {
            throw std::invalid_argument("exponential term " + std::to_string(j + 1) +
                                        " has a non-finite coefficient");
        }
        if (t.b < 0.0) {
            throw std::invalid_argument("exponential term " + std::to_string(j + 1) +
                                        " has b < 0: the function would grow without bound");
        }
        terms_[j] = t;
    }
    count_ = static_cast<int>(terms.size());
}

double IndicialFunction::value(double s) const {
    double phi = 1.0;
    for (int j = 0; j < count_; ++j) phi -= terms_[j].a * std::exp(-terms_[j].b * s);
    return phi;
}

double IndicialFunction::largest_weight() const {
    double w = 0.0;
    for (int j = 0; j < count_; ++j) w = std::max(w, std::abs(terms_[j].a));
    return w;
}

bool is_ill_conditioned(const IndicialFunction& f) {
    return std::abs(f.initial_value()) > kLargeInitialValue || f.largest_weight() > kLargeWeight;
}

double IndicialFunction::derivative(double s) const {
    double d = 0.0;
    for (int j = 0; j < count_; ++j) d += terms_[j].a * terms_[j].b * std::exp(-terms_[j].b * s);
    return d;
}

double IndicialFunction::initial_value() const {
    double phi0 = 1.0;
    for (int j = 0; j < count_; ++j) phi0 -= terms_[j].a;
    return phi0;
}

std::complex<double> IndicialFunction::frequency_response(double k) const {
    const std::complex<double> ik(0.0, k);
    std::complex<double> t = 1.0;
    for (int j = 0; j < count_; ++j) t -= terms_[j].a * ik / (terms_[j].b + ik);
    return t;
}

}  // namespace windloads::aero
