#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "windloads/aero/indicial_function.hpp"

using windloads::aero::IndicialFunction;

TEST(IndicialFunction, ValueDerivativeAndInitialValueAgree) {
    const IndicialFunction phi({{-0.392, 0.008}, {-3.653, 1.155}});
    EXPECT_DOUBLE_EQ(phi.initial_value(), 1.0 + 0.392 + 3.653);
    EXPECT_DOUBLE_EQ(phi.value(0.0), phi.initial_value());
    EXPECT_NEAR(phi.value(1e6), 1.0, 1e-12);  // a0 = 1
    for (double s : {0.0, 0.3, 2.0, 40.0}) {
        const double h = 1e-5;
        const double numeric = (phi.value(s + h) - phi.value(s - h)) / (2 * h);
        EXPECT_NEAR(phi.derivative(s), numeric, 1e-7) << "s = " << s;
    }
}

TEST(IndicialFunction, FrequencyResponseIsTheFourierIntegralOfTheResponse) {
    // T(k) = Phi(0) + ∫_0^∞ Phi'(σ) e^{-ikσ} dσ, integrated numerically (Simpson) as a check of
    // the closed form 1 - sum a i k / (b + i k).
    const IndicialFunction phi({{0.305, 0.39}, {1.2, 3.0}});
    for (double k : {0.1, 0.5, 2.0}) {
        const double h = 1e-3;
        const int n = 200000;  // σ up to 200: e^{-0.39 * 200} is negligible
        std::complex<double> sum = 0.0;
        for (int i = 0; i <= n; ++i) {
            const double sigma = i * h;
            const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
            sum += w * phi.derivative(sigma) * std::exp(std::complex<double>(0.0, -k * sigma));
        }
        const auto numeric = phi.initial_value() + sum * h / 3.0;
        EXPECT_NEAR(std::abs(numeric - phi.frequency_response(k)), 0.0, 1e-9) << "k = " << k;
    }
}

TEST(IndicialFunction, ConstantTermHasNoMemory) {
    const IndicialFunction phi({{0.039, 0.0}});  // Akashi's Phi_Mh
    EXPECT_DOUBLE_EQ(phi.derivative(0.0), 0.0);
    EXPECT_DOUBLE_EQ(phi.value(123.0), 1.0 - 0.039);
    EXPECT_NEAR(std::abs(phi.frequency_response(0.7) - (1.0 - 0.039)), 0.0, 1e-15);
}

TEST(IndicialFunction, RejectsBadTerms) {
    EXPECT_THROW(IndicialFunction(std::vector<windloads::aero::ExponentialTerm>{}), std::invalid_argument);
    EXPECT_THROW(IndicialFunction({{1, 1}, {1, 1}, {1, 1}, {1, 1}, {1, 1}}), std::invalid_argument);
    EXPECT_THROW(IndicialFunction({{0.5, -0.1}}), std::invalid_argument);
    EXPECT_THROW(IndicialFunction({{std::numeric_limits<double>::quiet_NaN(), 0.1}}), std::invalid_argument);
    EXPECT_THROW(IndicialFunction({{0.5, std::numeric_limits<double>::infinity()}}), std::invalid_argument);
    EXPECT_NO_THROW(IndicialFunction({{1, 1}, {1, 1}, {1, 1}, {1, 1}}));
}
