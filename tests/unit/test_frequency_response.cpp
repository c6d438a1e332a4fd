// The exact scheme against T(k), the thesis' chapter VII experiment (MODEL.md).
#include <gtest/gtest.h>

#include <cmath>

#include "windloads/aero/thin_airfoil.hpp"
#include "test_support.hpp"
#include "tools/forced_oscillation.hpp"

using namespace windloads;

namespace {
constexpr double kPi = 3.14159265358979323846;

void expect_matches_reference(const std::string& deck_name, double ds, const std::vector<double>& ks,
                              double amplitude_tolerance, double phase_tolerance,
                              aero::InputInterpolation interpolation = aero::InputInterpolation::quadratic) {
    const auto deck = test_support::shipped_deck(deck_name);
    for (auto input : {tools::ForcedInput::alpha, tools::ForcedInput::heave}) {
        for (double k : ks) {
            tools::ForcedOscillationCase c;
            c.deck = deck;
            c.input = input;
            c.reduced_frequency = k;
            c.step = ds;
            c.interpolation = interpolation;
            const auto r = tools::run_forced_oscillation(c);
            for (int lift = 0; lift < 2; ++lift) {
                const auto& fit = lift ? r.lift : r.moment;
                const auto ref = lift ? r.lift_reference : r.moment_reference;
                const std::string what = deck_name + " " + tools::name(input) + (lift ? " lift" : " moment") +
                                         " k=" + std::to_string(k) + " ds=" + std::to_string(ds) + " " +
                                         tools::name(interpolation);
                EXPECT_LE(std::abs(fit.amplitude / std::abs(ref) - 1.0), amplitude_tolerance) << what;
                EXPECT_LE(std::abs(std::remainder(fit.phase - std::arg(ref), 2 * kPi)), phase_tolerance) << what;
            }
        }
    }
}
const std::vector<double> kFine{0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.5, 2.0};
const std::vector<double> kCoarse{0.1, 0.2, 0.5, 0.75, 1.0};
}  // namespace

TEST(FrequencyResponse, AkashiExactSchemeAtThesisStep) { expect_matches_reference("akashi", 0.01, kFine, 5e-4, 5e-4); }
TEST(FrequencyResponse, TsurumiExactSchemeAtThesisStep) { expect_matches_reference("tsurumi", 0.01, kFine, 5e-4, 5e-4); }
TEST(FrequencyResponse, FlatPlateExactSchemeAtThesisStep) { expect_matches_reference("flat_plate", 0.01, kFine, 5e-4, 5e-4); }
// The piecewise-linear update alone meets the ds = 0.01 bounds too; at ds = 0.1 it misses the
// phase bound on Akashi's Phi_Lh (3.4e-3 rad at k = 1), hence the quadratic default.
TEST(FrequencyResponse, LinearInputInterpolationAtThesisStep) {
    for (const char* deck : {"akashi", "tsurumi", "flat_plate"}) {
        expect_matches_reference(deck, 0.01, kFine, 5e-4, 5e-4, aero::InputInterpolation::linear);
    }
}
TEST(FrequencyResponse, AkashiExactSchemeAtCoarsestStep) { expect_matches_reference("akashi", 0.1, kCoarse, 5e-3, 2e-3); }
TEST(FrequencyResponse, TsurumiExactSchemeAtCoarsestStep) { expect_matches_reference("tsurumi", 0.1, kCoarse, 5e-3, 2e-3); }
TEST(FrequencyResponse, FlatPlateExactSchemeAtCoarsestStep) { expect_matches_reference("flat_plate", 0.1, kCoarse, 5e-3, 2e-3); }

TEST(FrequencyResponse, ThesisSchemeTruncationShowsInAkashiMoment) {
    // The truncated rectangle sum misses Akashi's moment by several percent (b = 0.025 term keeps
    // 61% of its weight beyond s_L = 20), while the exact scheme does not.
    tools::ForcedOscillationCase c;
    c.deck = test_support::shipped_deck("akashi");
    c.reduced_frequency = 0.2;
    c.scheme = aero::MemoryScheme::thesis_sum;
    const auto thesis = tools::run_forced_oscillation(c);
    EXPECT_GT(std::abs(thesis.moment.amplitude / std::abs(thesis.moment_reference) - 1.0), 0.03);
}

TEST(ThinAirfoil, TheodorsenMatchesTabulatedValues) {
    // Theodorsen's function tables (e.g. Bisplinghoff, Ashley & Halfman): C(0.2) = 0.7276 - 0.1886 i,
    // C(0.5) = 0.5979 - 0.1507 i, C(1) = 0.5394 - 0.1003 i; C(k) -> 1/2 as k -> ∞.
    EXPECT_NEAR(aero::theodorsen(0.2).real(), 0.7276, 2e-4);
    EXPECT_NEAR(aero::theodorsen(0.2).imag(), -0.1886, 2e-4);
    EXPECT_NEAR(aero::theodorsen(0.5).real(), 0.5979, 2e-4);
    EXPECT_NEAR(aero::theodorsen(0.5).imag(), -0.1507, 2e-4);
    EXPECT_NEAR(aero::theodorsen(1.0).real(), 0.5394, 2e-4);
    EXPECT_NEAR(aero::theodorsen(1.0).imag(), -0.1003, 2e-4);
    EXPECT_NEAR(std::abs(aero::theodorsen(200.0) - 0.5), 0.0, 1e-3);
}

TEST(ThinAirfoil, JonesWagnerApproximationStaysNearTheodorsen) {
    const auto wagner = aero::wagner_jones();
    for (double k = 0.05; k <= 2.0 + 1e-12; k += 0.01) {
        EXPECT_LE(std::abs(wagner.frequency_response(k) - aero::theodorsen(k)), 0.015) << "k = " << k;
    }
}

TEST(ThinAirfoil, ShippedFlatPlateUsesJonesAndKussner) {
    const auto deck = test_support::shipped_deck("flat_plate");
    for (double k : {0.1, 1.0}) {
        EXPECT_NEAR(std::abs(deck.lift_alpha.frequency_response(k) - aero::wagner_jones().frequency_response(k)), 0, 1e-15);
        EXPECT_NEAR(std::abs(deck.lift_gust->frequency_response(k) - aero::kussner().frequency_response(k)), 0, 1e-15);
    }
    EXPECT_NEAR(deck.lift_gust->initial_value(), 0.0, 1e-15);  // psi(0) = 0
}
