#include <gtest/gtest.h>

#include <cmath>

#include "windloads/aero/truncated_sum.hpp"
#include "test_support.hpp"

using namespace windloads;

TEST(TruncatedSum, ImpulseResponseIsTheSampledKernelUntilSL) {
    // One unit sample at step 0, zeros after: eq. 6.3 gives Phi'(n ds) ds for n ds <= s_L, then 0.
    const aero::IndicialFunction phi({{-0.392, 0.008}, {-3.653, 1.155}});
    const double ds = 0.1, sL = 2.0;
    const aero::TruncatedSumKernel kernel({phi}, ds, sL, aero::KernelEvaluation::on_the_fly);
    EXPECT_EQ(kernel.lag_count(), 21u);
    aero::TruncatedHistory history;
    for (int n = 0; n < 40; ++n) {
        const double x = n == 0 ? 1.0 : 0.0;
        push_sample(kernel, history, &x);
        double r = 0.0;
        truncated_responses(kernel, history, &r);
        const double expected = n == 0 ? phi.initial_value() + phi.derivative(0.0) * ds
                                       : (n <= 20 ? phi.derivative(n * ds) * ds : 0.0);
        EXPECT_NEAR(r, expected, 1e-15) << "n = " << n;
    }
}

TEST(TruncatedSum, MatchesEquation63ByHand) {
    const aero::IndicialFunction phi({{0.305, 0.39}});
    const double ds = 0.05, sL = 1.0;  // N = 20
    const aero::TruncatedSumKernel kernel({phi}, ds, sL, aero::KernelEvaluation::tabulated);
    aero::TruncatedHistory history;
    std::vector<double> xs;
    for (int n = 0; n < 60; ++n) {
        xs.push_back(std::sin(0.3 * n) + 0.1 * n);
        push_sample(kernel, history, &xs.back());
        double r = 0.0;
        truncated_responses(kernel, history, &r);
        double expected = phi.initial_value() * xs[static_cast<std::size_t>(n)];
        for (int m = 0; m <= std::min(n, 20); ++m) expected += phi.derivative(m * ds) * xs[static_cast<std::size_t>(n - m)] * ds;
        EXPECT_NEAR(r, expected, 1e-13) << "n = " << n;
    }
}

TEST(TruncatedSum, TabulatedAndOnTheFlyKernelsGiveTheSameBits) {
    auto deck = test_support::shipped_deck("akashi");
    const std::vector<aero::IndicialFunction> fs{deck.lift_alpha, deck.lift_heave, deck.moment_alpha, deck.moment_heave};
    const aero::TruncatedSumKernel table(fs, 0.01, 20.0, aero::KernelEvaluation::tabulated);
    const aero::TruncatedSumKernel fly(fs, 0.01, 20.0, aero::KernelEvaluation::on_the_fly);
    EXPECT_EQ(table.lag_count(), 2001u);  // floor(20 / 0.01) + 1
    aero::TruncatedHistory h1, h2;
    for (int n = 0; n < 2500; ++n) {
        const double x[4] = {std::cos(0.01 * n), std::sin(0.02 * n), 0.3, -0.1 * std::cos(0.05 * n)};
        push_sample(table, h1, x);
        push_sample(fly, h2, x);
    }
    double r1[4], r2[4];
    truncated_responses(table, h1, r1);
    truncated_responses(fly, h2, r2);
    EXPECT_TRUE(test_support::same_bits(r1, r2));
}

TEST(TruncatedSum, SectionRejectsAStepOtherThanItsOwn) {
    aero::SectionParameters p;
    p.deck = test_support::shipped_deck("akashi");
    p.scheme = aero::MemoryScheme::thesis_sum;
    p.thesis.step = 0.01;
    const aero::SectionModel model(p);
    auto state = model.initial_state();
    const double dt = 0.01 * p.deck.width / (2.0 * p.mean_wind_speed);
    aero::SectionInput in;
    EXPECT_TRUE(model.step(state, in).valid());
    in.time = dt;
    EXPECT_TRUE(model.step(state, in).valid());
    const auto before = state;
    in.time = 2.5 * dt;
    const auto loads = model.step(state, in);
    EXPECT_TRUE(loads.status & aero::status::step_not_supported);
    EXPECT_TRUE(test_support::same_bits(state, before));
}
