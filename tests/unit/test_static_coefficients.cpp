#include <gtest/gtest.h>

#include <cmath>

#include "windloads/aero/static_coefficients.hpp"

using windloads::aero::CoefficientCurve;
using windloads::aero::StaticCoefficients;

TEST(StaticCoefficients, PolynomialValueAndSlope) {
    const auto c = CoefficientCurve::polynomial({0.1, -2.0, 3.0, 0.0, 0.0, 0.0, 0.0, 5.0});
    const double a = 0.07;
    EXPECT_NEAR(c.value(a), 0.1 - 2.0 * a + 3.0 * a * a + 5.0 * std::pow(a, 7), 1e-15);
    EXPECT_NEAR(c.slope(a), -2.0 + 6.0 * a + 35.0 * std::pow(a, 6), 1e-14);
    EXPECT_THROW(CoefficientCurve::polynomial({}), std::invalid_argument);
    EXPECT_THROW(CoefficientCurve::polynomial(std::vector<double>(9, 1.0)), std::invalid_argument);
}

TEST(StaticCoefficients, SplineInterpolatesIsSmoothAndKeepsStraightLines) {
    const std::vector<double> x{-0.1, -0.05, 0.0, 0.02, 0.1};
    std::vector<double> curved, straight;
    for (double a : x) {
        curved.push_back(0.3 + std::sin(8 * a));
        straight.push_back(0.2 - 3.37 * a);
    }
    const auto c = CoefficientCurve::spline(x, curved);
    const auto l = CoefficientCurve::spline(x, straight);
    for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(c.value(x[i]), curved[i], 1e-15);
    for (double a = -0.1; a <= 0.1; a += 0.003) {
        EXPECT_NEAR(l.value(a), 0.2 - 3.37 * a, 1e-14);
        EXPECT_NEAR(l.slope(a), -3.37, 1e-12);
    }
    for (std::size_t i = 1; i + 1 < x.size(); ++i) {  // C1 across interior knots
        EXPECT_NEAR(c.slope(x[i] - 1e-9), c.slope(x[i] + 1e-9), 1e-6);
    }
    // Slope matches a finite difference inside an interval.
    EXPECT_NEAR(c.slope(0.05), (c.value(0.05 + 1e-6) - c.value(0.05 - 1e-6)) / 2e-6, 1e-6);
    EXPECT_THROW(CoefficientCurve::spline({0.0, 0.0}, {1.0, 2.0}), std::invalid_argument);
    EXPECT_THROW(CoefficientCurve::spline({0.0}, {1.0}), std::invalid_argument);
}

TEST(StaticCoefficients, ValidityRange) {
    const StaticCoefficients s(CoefficientCurve::polynomial({1.0}), CoefficientCurve::polynomial({0.0, -1.0}),
                               CoefficientCurve::polynomial({0.0, 0.3}), -0.1, 0.1);
    EXPECT_TRUE(s.is_valid(0.1));
    EXPECT_FALSE(s.is_valid(0.1000001));
    EXPECT_FALSE(s.is_valid(-0.2));
    EXPECT_DOUBLE_EQ(s.at(0.05).lift, -0.05);
    EXPECT_DOUBLE_EQ(s.slopes_at(0.05).moment, 0.3);
    EXPECT_THROW(StaticCoefficients(CoefficientCurve::polynomial({1.0}), CoefficientCurve::polynomial({1.0}),
                                    CoefficientCurve::polynomial({1.0}), 0.1, -0.1),
                 std::invalid_argument);
}
