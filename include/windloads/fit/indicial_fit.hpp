// Identification of indicial functions from frequency responses (thesis V.d, eq. 5.21 with the
// signs of MODEL.md): find a_j, b_j >= 0 (a0 = 1) so that T(k) = 1 - sum a_j i k / (b_j + i k)
// matches a target T(k_m) at the measured reduced frequencies, by nonlinear least squares
// (Levenberg–Marquardt, Eigen's unsupported module) from several starting points.
#pragma once

#include <complex>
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

// Fits n = terms (1..4) exponential terms.  Throws std::invalid_argument for mismatched inputs,
// non-finite values, k <= 0, or fewer than terms + 1 frequencies.
FunctionFit fit_indicial_function(const std::vector<double>& k, const std::vector<std::complex<double>>& target, int terms);

// Chooses n in 1..max_terms by Schwarz's (Bayesian) information criterion, the frequencies
// allowing.  (The corrected Akaike criterion picked 3-4 terms on noisy one-term data.)
FunctionFit fit_indicial_function_auto(const std::vector<double>& k, const std::vector<std::complex<double>>& target,
                                       int max_terms = 4);

struct DeckFit {
    FunctionFit lift_alpha, lift_heave, moment_alpha, moment_heave;
};

// The four self-excited functions from measured flutter derivatives (terms 0: chosen per function).
DeckFit fit_deck(const std::vector<aero::FlutterDerivatives>& measured, double lift_slope, double moment_slope, int terms);

}  // namespace windloads::fit
