#include "windloads/fit/indicial_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>
#include <unsupported/Eigen/LevenbergMarquardt>

namespace windloads::fit {

namespace {

using Complex = std::complex<double>;

// Parameters x = [a_1..a_n, beta_1..beta_n] with b_j = beta_j^2, so that b_j >= 0 holds without
// constraints.  Residuals: Re and Im of T(k_m) - target_m, m = 1..M.
struct ResponseResidual : Eigen::DenseFunctor<double> {
    ResponseResidual(const std::vector<double>& k, const std::vector<Complex>& target, int terms)
        : Eigen::DenseFunctor<double>(2 * terms, 2 * static_cast<int>(k.size())), k_(k), target_(target), n_(terms) {}

    int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
        for (std::size_t m = 0; m < k_.size(); ++m) {
            const Complex r = model(x, k_[m]) - target_[m];
            f[static_cast<Eigen::Index>(2 * m)] = r.real();
            f[static_cast<Eigen::Index>(2 * m + 1)] = r.imag();
        }
        return 0;
    }
    // dT/da_j = -ik/(b_j + ik),  dT/dbeta_j = 2 beta_j a_j ik/(b_j + ik)^2
    int df(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const {
        for (std::size_t m = 0; m < k_.size(); ++m) {
            const Complex ik(0.0, k_[m]);
            for (int j = 0; j < n_; ++j) {
                const double a = x[j], beta = x[n_ + j];
                const Complex d = beta * beta + ik;
                const Complex da = -ik / d;
                const Complex dbeta = 2.0 * beta * a * ik / (d * d);
                const auto row = static_cast<Eigen::Index>(2 * m);
                J(row, j) = da.real();
                J(row + 1, j) = da.imag();
                J(row, n_ + j) = dbeta.real();
                J(row + 1, n_ + j) = dbeta.imag();
            }
        }
        return 0;
    }
    Complex model(const Eigen::VectorXd& x, double k) const {
        const Complex ik(0.0, k);
        Complex t = 1.0;
        for (int j = 0; j < n_; ++j) t -= x[j] * ik / (x[n_ + j] * x[n_ + j] + ik);
        return t;
    }

    const std::vector<double>& k_;
    const std::vector<Complex>& target_;
    int n_;
};

// For fixed b the response is linear in a: the least-squares a for a starting set of b.
Eigen::VectorXd linear_weights(const std::vector<double>& k, const std::vector<Complex>& target,
                               const std::vector<double>& b) {
    const auto M = static_cast<Eigen::Index>(k.size());
    const auto n = static_cast<Eigen::Index>(b.size());
    Eigen::MatrixXd A(2 * M, n);
    Eigen::VectorXd y(2 * M);
    for (Eigen::Index m = 0; m < M; ++m) {
        const Complex ik(0.0, k[static_cast<std::size_t>(m)]);
        const Complex rhs = 1.0 - target[static_cast<std::size_t>(m)];  // sum a_j ik/(b_j + ik)
        y[2 * m] = rhs.real();
        y[2 * m + 1] = rhs.imag();
        for (Eigen::Index j = 0; j < n; ++j) {
            const Complex basis = ik / (b[static_cast<std::size_t>(j)] + ik);
            A(2 * m, j) = basis.real();
            A(2 * m + 1, j) = basis.imag();
        }
    }
    return A.colPivHouseholderQr().solve(y);
}

// Every n-subset of the candidate decay rates, as starting points.
void subsets(const std::vector<double>& candidates, int n, std::size_t from, std::vector<double>& current,
             std::vector<std::vector<double>>& out) {
    if (static_cast<int>(current.size()) == n) {
        out.push_back(current);
        return;
    }
    for (std::size_t i = from; i < candidates.size(); ++i) {
        current.push_back(candidates[i]);
        subsets(candidates, n, i + 1, current, out);
        current.pop_back();
    }
}

void check_inputs(const std::vector<double>& k, const std::vector<Complex>& target, int terms) {
    if (terms < 1 || terms > aero::kMaxExponentialTerms) throw std::invalid_argument("the number of terms must be 1 to 4");
    if (k.size() != target.size()) throw std::invalid_argument("as many targets as reduced frequencies are needed");
    if (k.size() < static_cast<std::size_t>(terms) + 1) {
        throw std::invalid_argument(std::to_string(k.size()) + " frequencies cannot determine " + std::to_string(terms) +
                                    " terms: at least " + std::to_string(terms + 1) + " are needed");
    }
    for (std::size_t m = 0; m < k.size(); ++m) {
        if (!(std::isfinite(k[m]) && k[m] > 0.0) || !std::isfinite(target[m].real()) || !std::isfinite(target[m].imag())) {
            throw std::invalid_argument("frequency " + std::to_string(m + 1) + ": k must be finite and > 0, T finite");
        }
    }
}

FunctionFit summarise(const std::vector<double>& k, const std::vector<Complex>& target, const aero::IndicialFunction& f,
                      int terms) {
    FunctionFit fit;
    fit.function = f;
    fit.terms = terms;
    for (std::size_t m = 0; m < k.size(); ++m) {
        const double e = std::abs(f.frequency_response(k[m]) - target[m]);
        fit.rss += e * e;
        fit.max_abs = std::max(fit.max_abs, e);
    }
    const double M = static_cast<double>(k.size());
    fit.rms = std::sqrt(fit.rss / M);
    const double N = 2.0 * M, p = 2.0 * terms;
    // Schwarz's criterion on 2M real residuals.  Residuals at rounding level (1e-24 of the target's
    // energy) count as one exact fit, so that among exact fits the fewest terms win.
    double energy = 0.0;
    for (const auto& t : target) energy += std::norm(t);
    fit.bic = N * std::log(std::max(fit.rss, 1e-24 * energy + 1e-300) / N) + p * std::log(N);
    return fit;
}

}  // namespace

FunctionFit fit_indicial_function(const std::vector<double>& k, const std::vector<Complex>& target, int terms) {
    check_inputs(k, target, terms);
    // Decay rates from "no memory" to faster than any k measured, log-spaced.
    const std::vector<double> candidates{0.0, 0.01, 0.04, 0.15, 0.5, 1.5, 5.0, 15.0};
    std::vector<std::vector<double>> starts;
    std::vector<double> current;
    subsets(candidates, terms, 0, current, starts);

    ResponseResidual residual(k, target, terms);
    double best = std::numeric_limits<double>::infinity();
    Eigen::VectorXd best_x;
    for (const auto& b : starts) {
        Eigen::VectorXd x(2 * terms);
        x.head(terms) = linear_weights(k, target, b);
        for (int j = 0; j < terms; ++j) x[terms + j] = std::sqrt(b[static_cast<std::size_t>(j)]);
        Eigen::LevenbergMarquardt<ResponseResidual> lm(residual);
        lm.setMaxfev(200 * (terms + 1));
        lm.setXtol(1e-14);
        lm.setFtol(1e-16);
        lm.minimize(x);
        Eigen::VectorXd f(2 * static_cast<Eigen::Index>(k.size()));
        residual(x, f);
        const double rss = f.squaredNorm();
        if (std::isfinite(rss) && x.allFinite() && rss < best) {
            best = rss;
            best_x = x;
        }
    }
    if (best_x.size() == 0) throw std::runtime_error("the fit did not converge from any starting point");
    std::vector<aero::ExponentialTerm> result;
    for (int j = 0; j < terms; ++j) result.push_back({best_x[j], best_x[terms + j] * best_x[terms + j]});
    std::sort(result.begin(), result.end(), [](const auto& l, const auto& r) { return l.b < r.b; });
    return summarise(k, target, aero::IndicialFunction(result), terms);
}

FunctionFit fit_indicial_function_auto(const std::vector<double>& k, const std::vector<Complex>& target, int max_terms) {
    FunctionFit best;
    bool have = false;
    for (int n = 1; n <= std::min(max_terms, aero::kMaxExponentialTerms); ++n) {
        if (k.size() < static_cast<std::size_t>(n) + 1 || 2 * k.size() <= static_cast<std::size_t>(2 * n + 1)) break;
        auto fit = fit_indicial_function(k, target, n);
        if (!have || fit.bic < best.bic) {
            best = fit;
            have = true;
        }
    }
    if (!have) throw std::invalid_argument(std::to_string(k.size()) + " frequencies are too few for even one term");
    return best;
}

DeckFit fit_deck(const std::vector<aero::FlutterDerivatives>& measured, double lift_slope, double moment_slope, int terms) {
    std::vector<double> k;
    std::vector<Complex> la, lh, ma, mh;
    for (const auto& fd : measured) {
        const auto t = aero::responses_from_derivatives(fd, lift_slope, moment_slope);
        k.push_back(fd.reduced_frequency);
        la.push_back(t.lift_alpha);
        lh.push_back(t.lift_heave);
        ma.push_back(t.moment_alpha);
        mh.push_back(t.moment_heave);
    }
    auto one = [&](const std::vector<Complex>& target) {
        return terms == 0 ? fit_indicial_function_auto(k, target) : fit_indicial_function(k, target, terms);
    };
    return {one(la), one(lh), one(ma), one(mh)};
}

}  // namespace windloads::fit
