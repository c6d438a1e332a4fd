// Static aerodynamic coefficients C_D, C_L, C_M as functions of the angle of attack (radians),
// Scanlan's convention (MODEL.md: lift positive down, moment nose-up, drag downwind).
//
// Two forms: a polynomial of degree <= 7 in radians (thesis VI.b fitted one to 8 measurements), or
// a table of measurements through which a natural cubic spline is passed (C2, so C_D' used by the
// buffeting drag term is continuous).  Both carry the angle range over which they hold: the
// thesis' polynomials hold on ±6°, the linear theory on about ±5°.
#pragma once

#include <array>
#include <vector>

namespace windloads::aero {

struct AeroCoefficients {
    double drag = 0.0;    // C_D
    double lift = 0.0;    // C_L
    double moment = 0.0;  // C_M
};

// One coefficient curve c(alpha).
class CoefficientCurve {
public:
    // c(alpha) = sum_i c_i alpha^i, 1 to 8 coefficients.  Throws std::invalid_argument.
    static CoefficientCurve polynomial(std::vector<double> coefficients);
    // Natural cubic spline through (angle_i, value_i), angles strictly increasing, >= 2 points.
    static CoefficientCurve spline(std::vector<double> angles, std::vector<double> values);

    double value(double alpha) const;
    double slope(double alpha) const;

private:
    struct SplinePoint {
        std::size_t interval;
        double width, weight_left, weight_right;  // h, A = (x_{i+1} - alpha)/h, B = 1 - A
    };
    SplinePoint locate(double alpha) const;

    std::vector<double> polynomial_;                  // used when knots_ is empty
    std::vector<double> knots_, values_, curvature_;  // spline: second derivatives at the knots
};

class StaticCoefficients {
public:
    // C_D = C_L = C_M = 0 everywhere, valid everywhere.
    StaticCoefficients();
    StaticCoefficients(CoefficientCurve drag, CoefficientCurve lift, CoefficientCurve moment,
                       double valid_min, double valid_max);

    AeroCoefficients at(double alpha) const;
    AeroCoefficients slopes_at(double alpha) const;
    double valid_min() const { return valid_min_; }  // radians
    double valid_max() const { return valid_max_; }
    bool is_valid(double alpha) const { return alpha >= valid_min_ && alpha <= valid_max_; }

private:
    CoefficientCurve drag_, lift_, moment_;
    double valid_min_, valid_max_;
};

}  // namespace windloads::aero
