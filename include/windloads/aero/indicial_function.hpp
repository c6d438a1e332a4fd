// Indicial functions as sums of exponentials (thesis eq. 5.14, MODEL.md "Indicial functions").
//
//     Phi(s) = 1 - sum_{j=1..n} a_j exp(-b_j s),   a0 = 1 fixed, 1 <= n <= 4, b_j >= 0
//
// s is the dimensionless time in semichords travelled, s = 2 U t / B.  A term with b_j = 0 is a
// constant: it lowers Phi(0) and carries no memory (Akashi's Phi_Mh is one).
#pragma once

#include <array>
#include <complex>
#include <vector>

namespace windloads::aero {

constexpr int kMaxExponentialTerms = 4;

struct ExponentialTerm {
    double a = 0.0;  // weight a_j (dimensionless)
    double b = 0.0;  // decay rate b_j per unit s, >= 0
};

class IndicialFunction {
public:
    // Phi(s) = 1: an instantaneous (quasi-steady) response.  Used as a neutral default.
    IndicialFunction() = default;
    // Throws std::invalid_argument for a term count outside 1..4, a non-finite coefficient or b < 0.
    explicit IndicialFunction(const std::vector<ExponentialTerm>& terms);

    int term_count() const { return count_; }
    const ExponentialTerm& term(int j) const { return terms_[static_cast<std::size_t>(j)]; }

    double value(double s) const;        // Phi(s)
    double derivative(double s) const;   // Phi'(s) = sum a_j b_j exp(-b_j s)
    double initial_value() const;        // Phi(0) = 1 - sum a_j
    double largest_weight() const;       // max_j |a_j|
    // Response to x = exp(i k s):  T(k) = 1 - sum_j a_j i k / (b_j + i k)   (MODEL.md)
    std::complex<double> frequency_response(double reduced_frequency) const;

private:
    std::array<ExponentialTerm, kMaxExponentialTerms> terms_{};
    int count_ = 0;
};

// Conditioning.  |Phi(0)| is the instantaneous response to an input step relative to the steady
// one, |a_j| the weight of one lag.  The shipped decks reach |Phi(0)| = 13.0 and |a_j| = 11.652
// (Akashi's Phi_Lh); fits that let fast lags stand for apparent-mass terms reach 1e5 to 1e9 (a
// flat plate's derivatives up to K = 8: a = 4.0e8, Phi(0) = -3.4e8), and a run that starts from
// rest multiplies its initial displacement by them.  100 flags those and none of the shipped
// decks: a factor of 7.7 above the largest shipped value, three orders of magnitude below the
// smallest pathological one seen.  Deck loading warns beyond these; windloads-fit reports them.
constexpr double kLargeInitialValue = 100.0;  // |Phi(0)|
constexpr double kLargeWeight = 100.0;        // max |a_j|
bool is_ill_conditioned(const IndicialFunction& f);

}  // namespace windloads::aero
