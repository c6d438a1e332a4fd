#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "windloads/aero/thin_airfoil.hpp"
#include "windloads/fit/indicial_fit.hpp"
#include "test_support.hpp"

using namespace windloads;

namespace {
constexpr double kPi = 3.14159265358979323846;

std::vector<double> log_spaced(double lo, double hi, int n) {
    std::vector<double> k;
    for (int i = 0; i < n; ++i) k.push_back(lo * std::pow(hi / lo, i / (n - 1.0)));
    return k;
}

std::vector<aero::FlutterDerivatives> derivatives_of(const aero::DeckAerodynamics& deck, const std::vector<double>& ks) {
    std::vector<aero::FlutterDerivatives> fds;
    for (double k : ks) fds.push_back(aero::equivalent_flutter_derivatives(deck, k));
    return fds;
}

// max over the data's range (a fine grid) of |T_a - T_b|
double max_difference(const aero::IndicialFunction& a, const aero::IndicialFunction& b, double lo, double hi) {
    double worst = 0.0;
    for (double k : log_spaced(lo, hi, 400)) worst = std::max(worst, std::abs(a.frequency_response(k) - b.frequency_response(k)));
    return worst;
}

void expect_round_trip(const std::string& name) {
    const auto deck = test_support::shipped_deck(name);
    const auto ks = log_spaced(0.1, 2.0, 15);
    const auto fds = derivatives_of(deck, ks);
    std::vector<double> k;
    std::vector<std::complex<double>> la, lh, ma, mh;
    for (const auto& fd : fds) {
        const auto t = aero::responses_from_derivatives(fd, deck.lift_slope, deck.moment_slope);
        k.push_back(fd.reduced_frequency);
        la.push_back(t.lift_alpha);
        lh.push_back(t.lift_heave);
        ma.push_back(t.moment_alpha);
        mh.push_back(t.moment_heave);
    }
    const std::pair<const aero::IndicialFunction*, const std::vector<std::complex<double>>*> cases[] = {
        {&deck.lift_alpha, &la}, {&deck.lift_heave, &lh}, {&deck.moment_alpha, &ma}, {&deck.moment_heave, &mh}};
    for (const auto& [truth, target] : cases) {
        const auto fit = fit::fit_indicial_function(k, *target, truth->term_count());
        EXPECT_LE(max_difference(fit.function, *truth, 0.1, 2.0), 1e-6) << name << " terms " << truth->term_count();
    }
}
}  // namespace

TEST(IndicialFit, ResponsesAndDerivativesConvertBothWays) {
    const auto deck = test_support::shipped_deck("tsurumi");
    const auto fd = aero::equivalent_flutter_derivatives(deck, 0.7);
    const auto t = aero::responses_from_derivatives(fd, deck.lift_slope, deck.moment_slope);
    EXPECT_NEAR(std::abs(t.lift_alpha - deck.lift_alpha.frequency_response(0.7)), 0.0, 1e-14);
    EXPECT_NEAR(std::abs(t.moment_heave - deck.moment_heave.frequency_response(0.7)), 0.0, 1e-14);
}

TEST(IndicialFit, AkashiRoundTrip) { expect_round_trip("akashi"); }
TEST(IndicialFit, TsurumiRoundTrip) { expect_round_trip("tsurumi"); }

TEST(IndicialFit, ThinPlateFitBeatsJonesHandFit) {
    // K (H1* - i H4*) = -2 pi C(k) and the same C for the other three functions.
    std::vector<aero::FlutterDerivatives> fds;
    const auto ks = log_spaced(0.05, 2.0, 30);
    for (double k : ks) {
        const auto c = aero::theodorsen(k);
        fds.push_back(aero::flutter_derivatives({c, c, c, c}, -2.0 * kPi, kPi / 2.0, k));
    }
    auto stats = [&](const aero::IndicialFunction& f) {
        double sum = 0.0, worst = 0.0;
        for (double k : ks) {
            const double e = std::abs(f.frequency_response(k) - aero::theodorsen(k));
            sum += e * e;
            worst = std::max(worst, e);
        }
        return std::make_pair(std::sqrt(sum / static_cast<double>(ks.size())), worst);
    };
    const auto jones = stats(aero::wagner_jones());
    const auto two = fit::fit_deck(fds, -2.0 * kPi, kPi / 2.0, 2);
    for (const auto* f : {&two.lift_alpha, &two.lift_heave, &two.moment_alpha, &two.moment_heave}) {
        const auto [rms, worst] = stats(f->function);
        EXPECT_LE(rms, 0.008);
        EXPECT_LE(rms, jones.first);
        EXPECT_LE(worst, 0.0145);
    }
    EXPECT_LE(stats(fit::fit_deck(fds, -2.0 * kPi, kPi / 2.0, 3).lift_heave.function).second, 0.005);
    EXPECT_LE(stats(fit::fit_deck(fds, -2.0 * kPi, kPi / 2.0, 4).lift_heave.function).second, 0.002);
    EXPECT_GT(jones.first, 0.010);  // this grid sees Jones' fit as the issue does (0.0118)
}

TEST(IndicialFit, FivePercentNoiseKeepsTheResponseWithinThreePercent) {
    // Each derivative times (1 + 0.05 e), e standard normal, 20 frequencies, terms chosen by the
    // information criterion.  Stated bound, over the data's range and relative to max |T|: RMS of
    // |T_fit - T| <= 3% and max <= 8% (the worst is at the ends, where fewest points constrain).
    const auto deck = test_support::shipped_deck("tsurumi");
    const auto ks = log_spaced(0.1, 2.0, 20);
    for (unsigned seed : {2024u, 1u}) {
        auto fds = derivatives_of(deck, ks);
        std::mt19937_64 rng(seed);
        std::normal_distribution<double> noise(0.0, 0.05);
        for (auto& fd : fds) {
            for (auto& h : fd.H) h *= 1.0 + noise(rng);
            for (auto& a : fd.A) a *= 1.0 + noise(rng);
        }
        const auto fit = fit::fit_deck(fds, deck.lift_slope, deck.moment_slope, 0);
        const std::pair<const fit::FunctionFit*, const aero::IndicialFunction*> cases[] = {
            {&fit.lift_alpha, &deck.lift_alpha}, {&fit.lift_heave, &deck.lift_heave},
            {&fit.moment_alpha, &deck.moment_alpha}, {&fit.moment_heave, &deck.moment_heave}};
        for (const auto& [fitted, truth] : cases) {
            double scale = 0.0, sum = 0.0, worst = 0.0;
            const auto grid = log_spaced(0.1, 2.0, 400);
            for (double k : grid) {
                scale = std::max(scale, std::abs(truth->frequency_response(k)));
                const double e = std::abs(fitted->function.frequency_response(k) - truth->frequency_response(k));
                sum += e * e;
                worst = std::max(worst, e);
            }
            EXPECT_LE(std::sqrt(sum / static_cast<double>(grid.size())), 0.03 * scale) << "seed " << seed;
            EXPECT_LE(worst, 0.08 * scale) << "seed " << seed;
        }
        EXPECT_EQ(fit.lift_alpha.terms, 3) << "seed " << seed;  // the criterion finds Tsurumi's three terms
    }
}

TEST(IndicialFit, AutomaticTermCountFitsNoiselessDataExactly) {
    const auto deck = test_support::shipped_deck("akashi");
    const auto fit = fit::fit_deck(derivatives_of(deck, log_spaced(0.1, 2.0, 15)), deck.lift_slope, deck.moment_slope, 0);
    EXPECT_LE(fit.lift_heave.rms, 1e-6);
    EXPECT_GE(fit.lift_heave.terms, 2);
    EXPECT_LE(fit.moment_heave.rms, 1e-6);
}

TEST(IndicialFit, RejectsTooFewFrequenciesAndBadValues) {
    const std::vector<std::complex<double>> t(3, {1.0, 0.0});
    EXPECT_THROW(fit::fit_indicial_function({0.1, 0.2, 0.3}, t, 3), std::invalid_argument);
    EXPECT_NO_THROW(fit::fit_indicial_function({0.1, 0.2, 0.3}, t, 2));
    EXPECT_THROW(fit::fit_indicial_function({0.1, -0.2, 0.3}, t, 1), std::invalid_argument);
    EXPECT_THROW(fit::fit_indicial_function({0.1, 0.2, 0.3}, {{1, 0}, {std::nan(""), 0}, {1, 0}}, 1), std::invalid_argument);
}
