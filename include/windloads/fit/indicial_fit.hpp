// Identification of indicial functions from frequency responses (thesis V.d, eq. 5.21 with the
// signs of MODEL.md): find a_j, b_j >= 0 (a0 = 1) so that T(k) = 1 - sum a_j i k / (b_j + i k)
// matches a target T(k_m) at the measured reduced frequencies, by nonlinear least squares
// (Levenberg–Marquardt, Eigen's unsupported module) from several starting points.
//
// Bounds.  Derivatives measured up to a high reduced frequency, where apparent-mass effects grow
// like K and K^2, have no sum of exponentials to match them: the unbounded fit then makes fast
// lags stand in for derivative terms (a = 4e8, b = 1.3e5 on Theodorsen's plate up to K = 8, so
// Phi(0) = 1 - sum a = -3.4e8), which match T(k) at the measured k but give an enormous
// instantaneous response to an input step.  FitBounds keeps every b_j below max_rate, |Phi(0)|
// below max_phi0 or every |a_j| below max_weight, by a smooth change of variables (no penalty):
// what a bound costs is the larger residual, which windloads-fit prints beside the unbounded one.
// A bound on b or on Phi(0) alone can leave a pair of large opposite weights with nearly equal
// rates (a difference quotient standing in for the derivative term); the bound on |a_j| cannot.
#pragma once

#include <complex>
#include <limits>
#include <vector>

#include "windloads/aero/flutter_derivatives.hpp"
#include "windloads/aero/indicial_function.hpp"

namespace windloads::fit {

struct FunctionFit {
    aero::IndicialFunction function;
    int terms = 0;
    double rss = 0.0;      // sum over k of |T - target|^2
    double rms = 0.0;      // sqrt(rss / M)
    double max_abs = 0.0;  // max over k of |T - target|
    double bic = 0.0;      // Schwarz's criterion N ln(RSS/N) + p ln N, N = 2M real residuals, p = 2n
};

struct FitBounds {
    // Reached only where the change of variables rounds to its limit (|Phi(0)| = 1 - sum a_j also
    // carries the rounding of the sum).
    double max_rate = std::numeric_limits<double>::infinity();    // every b_j <= max_rate
    double max_phi0 = std::numeric_limits<double>::infinity();    // |Phi(0)| = |1 - sum a_j| <= max_phi0
    double max_weight = std::numeric_limits<double>::infinity();  // every |a_j| <= max_weight (not with max_phi0)
    bool rate_bounded() const { return max_rate < std::numeric_limits<double>::infinity(); }
    bool phi0_bounded() const { return max_phi0 < std::numeric_limits<double>::infinity(); }
    bool weight_bounded() const { return max_weight < std::numeric_limits<double>::infinity(); }
    bool any() const { return rate_bounded() || phi0_bounded() || weight_bounded(); }
};

// Fits n = terms (1..4) exponential terms.  Throws std::invalid_argument for mismatched inputs,
// non-finite values, k <= 0, fewer than terms + 1 frequencies, or a bound that is not > 0.
// Without bounds the result is the same, bit for bit, as before bounds existed.
FunctionFit fit_indicial_function(const std::vector<double>& k, const std::vector<std::complex<double>>& target, int terms,
                                  const FitBounds& bounds = {});

// Chooses n in 1..max_terms by Schwarz's (Bayesian) information criterion, the frequencies
// allowing.  (The corrected Akaike criterion picked 3-4 terms on noisy one-term data.)
FunctionFit fit_indicial_function_auto(const std::vector<double>& k, const std::vector<std::complex<double>>& target,
                                       int max_terms = 4, const FitBounds& bounds = {});

struct DeckFit {
    FunctionFit lift_alpha, lift_heave, moment_alpha, moment_heave;
};

// The four self-excited functions from measured flutter derivatives (terms 0: chosen per function).
DeckFit fit_deck(const std::vector<aero::FlutterDerivatives>& measured, double lift_slope, double moment_slope, int terms,
                 const FitBounds& bounds = {});

}  // namespace windloads::fit
