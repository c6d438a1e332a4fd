#include "windloads/aero/static_coefficients.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace windloads::aero {

namespace {
void require_finite(const std::vector<double>& v, const char* what) {
    for (double x : v) {
        if (!std::isfinite(x)) throw std::invalid_argument(std::string(what) + " has a non-finite value");
    }
}
}  // namespace

CoefficientCurve CoefficientCurve::polynomial(std::vector<double> coefficients) {
    if (coefficients.empty() || coefficients.size() > 8) {
        throw std::invalid_argument("a static coefficient polynomial needs 1 to 8 coefficients (degree <= 7), got " +
                                    std::to_string(coefficients.size()));
    }
    require_finite(coefficients, "a static coefficient polynomial");
    CoefficientCurve c;
    c.polynomial_ = std::move(coefficients);
    return c;
}

CoefficientCurve CoefficientCurve::spline(std::vector<double> angles, std::vector<double> values) {
    const std::size_t n = angles.size();
    if (n < 2 || values.size() != n) {
        throw std::invalid_argument("a static coefficient table needs at least 2 rows");
    }
    require_finite(angles, "a static coefficient table");
    require_finite(values, "a static coefficient table");
    for (std::size_t i = 1; i < n; ++i) {
        if (!(angles[i] > angles[i - 1])) {
            throw std::invalid_argument("static coefficient table angles must be strictly increasing (row " +
                                        std::to_string(i + 1) + ")");
        }
    }
    // Natural spline: M_0 = M_{n-1} = 0; tridiagonal system for the interior second derivatives
    // (Thomas algorithm).
    std::vector<double> m(n, 0.0), c(n, 0.0), d(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = angles[i] - angles[i - 1];
        const double h1 = angles[i + 1] - angles[i];
        const double rhs = 6.0 * ((values[i + 1] - values[i]) / h1 - (values[i] - values[i - 1]) / h0);
        const double diag = 2.0 * (h0 + h1) - (i > 1 ? h0 * c[i - 1] : 0.0);
        c[i] = h1 / diag;
        d[i] = (rhs - (i > 1 ? h0 * d[i - 1] : 0.0)) / diag;
    }
    for (std::size_t i = n - 2; i >= 1; --i) {
        m[i] = d[i] - c[i] * m[i + 1];
        if (i == 1) break;
    }
    CoefficientCurve curve;
    curve.knots_ = std::move(angles);
    curve.values_ = std::move(values);
    curve.curvature_ = std::move(m);
    return curve;
}

CoefficientCurve::SplinePoint CoefficientCurve::locate(double alpha) const {
    // Interval, extrapolating the end cubics outside the table (flagged by the validity range).
    const auto upper = std::upper_bound(knots_.begin() + 1, knots_.end() - 1, alpha);
    const std::size_t i = static_cast<std::size_t>(upper - knots_.begin()) - 1;
    const double h = knots_[i + 1] - knots_[i];
    const double A = (knots_[i + 1] - alpha) / h;
    return {i, h, A, 1.0 - A};
}

double CoefficientCurve::value(double alpha) const {
    if (knots_.empty()) {
        double v = 0.0;
        for (auto it = polynomial_.rbegin(); it != polynomial_.rend(); ++it) v = v * alpha + *it;
        return v;
    }
    const auto [i, h, A, B] = locate(alpha);
    return A * values_[i] + B * values_[i + 1] +
           ((A * A * A - A) * curvature_[i] + (B * B * B - B) * curvature_[i + 1]) * h * h / 6.0;
}

double CoefficientCurve::slope(double alpha) const {
    if (knots_.empty()) {
        double d = 0.0;
        for (std::size_t i = polynomial_.size(); i-- > 1;) d = d * alpha + static_cast<double>(i) * polynomial_[i];
        return d;
    }
    const auto [i, h, A, B] = locate(alpha);
    return (values_[i + 1] - values_[i]) / h +
           (-(3.0 * A * A - 1.0) * curvature_[i] + (3.0 * B * B - 1.0) * curvature_[i + 1]) * h / 6.0;
}

StaticCoefficients::StaticCoefficients()
    : StaticCoefficients(CoefficientCurve::polynomial({0.0}), CoefficientCurve::polynomial({0.0}),
                         CoefficientCurve::polynomial({0.0}), -std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::infinity()) {}

StaticCoefficients::StaticCoefficients(CoefficientCurve drag, CoefficientCurve lift,
                                       CoefficientCurve moment, double valid_min, double valid_max)
    : drag_(std::move(drag)), lift_(std::move(lift)), moment_(std::move(moment)),
      valid_min_(valid_min), valid_max_(valid_max) {
    if (std::isnan(valid_min) || std::isnan(valid_max) || !(valid_min < valid_max)) {
        throw std::invalid_argument("the validity range of the static coefficients must have min < max");
    }
}

AeroCoefficients StaticCoefficients::at(double alpha) const {
    return {drag_.value(alpha), lift_.value(alpha), moment_.value(alpha)};
}

AeroCoefficients StaticCoefficients::slopes_at(double alpha) const {
    return {drag_.slope(alpha), lift_.slope(alpha), moment_.slope(alpha)};
}

}  // namespace windloads::aero
