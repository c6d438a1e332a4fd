#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "windloads/aero/truncated_sum.hpp"
#include "test_support.hpp"

using namespace windloads;

namespace {
// The response of a one-function kernel to one unit sample at step 0 and zeros after, steps 0..39.
std::vector<double> impulse_response(const aero::TruncatedSumKernel& kernel) {
    aero::TruncatedHistory history;
    std::vector<double> r(40, 0.0);
    for (std::size_t n = 0; n < r.size(); ++n) {
        const double x = n == 0 ? 1.0 : 0.0;
        push_sample(kernel, history, &x);
        truncated_responses(kernel, history, &r[n]);
    }
    return r;
}
}  // namespace

TEST(TruncatedSum, PrintedPairingImpulseResponseIsTheSampledKernelUntilSL) {
    // Eq. 6.3 as printed: Phi'(n ds) ds for n ds <= s_L, then 0.
    const aero::IndicialFunction phi({{-0.392, 0.008}, {-3.653, 1.155}});
    const double ds = 0.1, sL = 2.0;
    const aero::TruncatedSumKernel kernel({phi}, ds, sL, aero::KernelEvaluation::on_the_fly, aero::ThesisPairing::printed);
    EXPECT_EQ(kernel.lag_count(), 21u);  // k_L + 1
    const auto r = impulse_response(kernel);
    for (int n = 0; n < 40; ++n) {
        const double expected = n == 0 ? phi.initial_value() + phi.derivative(0.0) * ds
                                       : (n <= 20 ? phi.derivative(n * ds) * ds : 0.0);
        EXPECT_NEAR(r[static_cast<std::size_t>(n)], expected, 1e-15) << "n = " << n;
    }
}

TEST(TruncatedSum, ProgramPairingImpulseResponseIsTheKernelOneStepLaterOverNSamples) {
    // The appendix program: the input m steps ago meets Phi'((m + 1) ds), N = s_L / ds samples.
    const aero::IndicialFunction phi({{-0.392, 0.008}, {-3.653, 1.155}});
    const double ds = 0.1, sL = 2.0;
    const aero::TruncatedSumKernel kernel({phi}, ds, sL, aero::KernelEvaluation::tabulated);
    EXPECT_EQ(kernel.lag_count(), 20u);  // N
    const auto r = impulse_response(kernel);
    for (int n = 0; n < 40; ++n) {
        const double expected = n == 0 ? phi.initial_value() + phi.derivative(ds) * ds
                                       : (n < 20 ? phi.derivative((n + 1) * ds) * ds : 0.0);
        EXPECT_NEAR(r[static_cast<std::size_t>(n)], expected, 1e-15) << "n = " << n;
    }
}

TEST(TruncatedSum, MatchesEquation63ByHand) {
    const aero::IndicialFunction phi({{0.305, 0.39}});
    const double ds = 0.05, sL = 1.0;  // k_L = 20
    const aero::TruncatedSumKernel kernel({phi}, ds, sL, aero::KernelEvaluation::tabulated, aero::ThesisPairing::printed);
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

// The thesis' appendix program, its loop transcribed: alpha(1) the present input, alpha(l) the
// input l - 1 steps ago read back from the history file (zeros at the start), then
//     s = -N ds; do l = 1, N: F += dPhi(-s) alpha(N + 1 - l) ds; s = s + ds
// and the file rewritten with alpha(1..N) (so the oldest falls out).
TEST(TruncatedSum, MatchesTheThesisProgramsLoop) {
    const aero::IndicialFunction phi({{-0.365, 0.021}, {-11.652, 7.235}});  // Akashi's Phi_Lh
    const double ds = 0.01;
    const int N = 2000;  // s_L = 20, as printed
    const aero::TruncatedSumKernel kernel({phi}, ds, N * ds, aero::KernelEvaluation::on_the_fly);
    aero::TruncatedHistory history;
    std::vector<double> file(N, 0.0);  // the history file: lines 1..N
    for (int J = 1; J <= 3000; ++J) {
        std::vector<double> alpha(N + 1, 0.0);
        alpha[1] = std::cos(0.2 * J * ds);
        for (int l = 2; l <= N; ++l) alpha[l] = file[l - 2];  // read(30,*) alpha(l), l = 2..N
        double F = phi.initial_value() * alpha[1];
        double s = -N * ds;
        for (int l = 1; l <= N; ++l) {
            F += phi.derivative(-s) * alpha[N + 1 - l] * ds;
            s += ds;
        }
        for (int l = 1; l <= N; ++l) file[l - 1] = alpha[l];  // write(30,*) alpha(l), l = 1..N

        push_sample(kernel, history, &alpha[1]);
        double r = 0.0;
        truncated_responses(kernel, history, &r);
        // The program steps s by repeated additions of ds, so its lags differ from (m + 1) ds by
        // rounding (~1e-13 relative after 2000 additions), which Phi_Lh's large fast term carries
        // into F: same sum, other rounding.
        ASSERT_NEAR(r, F, 1e-10 * std::max(1.0, std::abs(F))) << "J = " << J;
    }
}

TEST(TruncatedSum, TabulatedAndOnTheFlyKernelsGiveTheSameBits) {
    auto deck = test_support::shipped_deck("akashi");
    const std::vector<aero::IndicialFunction> fs{deck.lift_alpha, deck.lift_heave, deck.moment_alpha, deck.moment_heave};
    for (auto pairing : {aero::ThesisPairing::program, aero::ThesisPairing::printed}) {
        const aero::TruncatedSumKernel table(fs, 0.01, 20.0, aero::KernelEvaluation::tabulated, pairing);
        const aero::TruncatedSumKernel fly(fs, 0.01, 20.0, aero::KernelEvaluation::on_the_fly, pairing);
        EXPECT_EQ(table.lag_count(), pairing == aero::ThesisPairing::program ? 2000u : 2001u);  // N or floor(20 / 0.01) + 1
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
}

// s_L infinite, summed recursively, is the same sum as a memory longer than the whole run.
TEST(TruncatedSum, TheWholeHistoryIsTheSumWithoutTruncation) {
    auto deck = test_support::shipped_deck("akashi");
    const std::vector<aero::IndicialFunction> fs{deck.lift_alpha, deck.lift_heave, deck.moment_alpha, deck.moment_heave};
    const double inf = std::numeric_limits<double>::infinity();
    for (auto pairing : {aero::ThesisPairing::program, aero::ThesisPairing::printed}) {
        const aero::TruncatedSumKernel whole(fs, 0.05, inf, aero::KernelEvaluation::tabulated, pairing);
        const aero::TruncatedSumKernel longer(fs, 0.05, 400.0, aero::KernelEvaluation::tabulated, pairing);  // > the run
        EXPECT_TRUE(whole.whole_history());
        EXPECT_EQ(whole.lag_count(), 0u);
        aero::TruncatedHistory h1, h2;
        for (int n = 0; n < 6000; ++n) {
            const double x[4] = {std::cos(0.01 * n), std::sin(0.02 * n), n < 3000 ? 0.3 : -0.2, -0.1 * std::cos(0.05 * n)};
            push_sample(whole, h1, x);
            push_sample(longer, h2, x);
            if (n % 7 != 0 && n < 7990) continue;
            double r1[4], r2[4];
            truncated_responses(whole, h1, r1);
            truncated_responses(longer, h2, r2);
            for (int f = 0; f < 4; ++f) ASSERT_NEAR(r1[f], r2[f], 1e-11) << "n = " << n << ", function " << f;
        }
    }
}

// A steady start with the whole history: the response of an input held since ever, which a very
// long held input approaches.
TEST(TruncatedSum, ASteadyStartOfTheWholeHistoryIsTheLongHeldInput) {
    const aero::IndicialFunction phi({{-0.392, 0.008}, {-3.653, 1.155}});
    const double inf = std::numeric_limits<double>::infinity();
    const aero::TruncatedSumKernel kernel({phi}, 0.1, inf, aero::KernelEvaluation::tabulated);
    const double x = 0.7;
    aero::TruncatedHistory steady, held;
    fill_steady(kernel, steady, &x);
    for (int n = 0; n < 40000; ++n) push_sample(kernel, held, &x);  // s = 4000: e^{-0.008 s} ~ 1e-14
    double a = 0.0, b = 0.0;
    truncated_responses(kernel, steady, &a);
    truncated_responses(kernel, held, &b);
    EXPECT_NEAR(a, b, 1e-12);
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
