// The frequency-domain flutter search (structure/flutter.hpp) against references it does not
// compute itself (issue 14, part 3): the closed-form static divergence speed, and a brute-force
// scan of the aeroelastic fixed points on fine grids of frequency and speed.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <ostream>
#include <vector>

#include <Eigen/Eigenvalues>

#include "config/span.hpp"
#include "config/structure.hpp"
#include "structure/flutter.hpp"
#include "test_support.hpp"
#include "windloads/aero/flutter_derivatives.hpp"

namespace windloads::structure {
void PrintTo(Instability kind, std::ostream* os) { *os << instability_name(kind); }
}  // namespace windloads::structure

using namespace windloads;
using Complex = std::complex<double>;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1.225;

// A thin flat plate as wide as a bridge deck (B = 38 m): Wagner's function for the motion, so
// its derivatives have no fitted band to leave (H1* < 0 at every K: heave is always damped).
aero::DeckAerodynamics wide_plate() {
    auto deck = test_support::shipped_deck("flat_plate");
    deck.width = 38.0;
    return deck;
}

structure::SectionOscillator section(double heave_hz, double pitch_hz) {
    structure::SectionOscillator s;  // the Tsurumi-like section's mass and inertia
    s.mass = 20000.0;
    s.inertia = 1.805e6;
    s.heave_frequency = heave_hz;
    s.pitch_frequency = pitch_hz;
    s.heave_damping = s.pitch_damping = 0.005;
    return s;
}

// The section's equations written out here from flutter.hpp's header (Scanlan's form, h down,
// lift down), the derivatives at circular frequency w, K = B w / U:
//   m h'' + 2 m zeta_h w_h h' + m w_h^2 h = q B   [K H1 h'/U + K H2 B a'/U + K^2 H3 a + K^2 H4 h/B]
//   I a'' + 2 I zeta_a w_a a' + I w_a^2 a = q B^2 [K A1 h'/U + K A2 B a'/U + K^2 A3 a + K^2 A4 h/B]
// as a first-order system of (h, a, h', a').
std::array<Complex, 4> section_eigenvalues(const aero::DeckAerodynamics& deck, const structure::SectionOscillator& s, double U,
                                           double w) {
    const double B = deck.width, q = 0.5 * kRho * U * U, K = B * w / U;
    const auto fd = aero::equivalent_flutter_derivatives(deck, K / 2.0);
    const double wh = 2.0 * kPi * s.heave_frequency, wa = 2.0 * kPi * s.pitch_frequency;
    Eigen::Matrix2d M, C, S;
    M << s.mass, 0.0, 0.0, s.inertia;
    C << 2.0 * s.mass * s.heave_damping * wh - q * B * K * fd.H[0] / U, -q * B * K * fd.H[1] * B / U,
        -q * B * B * K * fd.A[0] / U, 2.0 * s.inertia * s.pitch_damping * wa - q * B * B * K * fd.A[1] * B / U;
    S << s.mass * wh * wh - q * B * K * K * fd.H[3] / B, -q * B * K * K * fd.H[2], -q * B * B * K * K * fd.A[3] / B,
        s.inertia * wa * wa - q * B * B * K * K * fd.A[2];
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    A.topRightCorner(2, 2).setIdentity();
    A.bottomLeftCorner(2, 2) = -M.inverse() * S;
    A.bottomRightCorner(2, 2) = -M.inverse() * C;
    const Eigen::Vector4cd ev = Eigen::EigenSolver<Eigen::Matrix4d>(A).eigenvalues();
    return {ev[0], ev[1], ev[2], ev[3]};
}

// Every fixed point of the frequency iteration at speed U: the eigenvalues lambda(w) with
// Im lambda(w) = w, w in (0, w_max].  Brute force: count the eigenvalues above the line
// Im lambda = w on a grid of n frequencies; where the count changes a root lies in the cell,
// found by bisection on the count.  No iteration, no tracking.
template <typename Eigenvalues>
std::vector<Complex> fixed_points(const Eigenvalues& eigenvalues, double w_max, int n) {
    auto above = [&](double w) {
        int c = 0;
        for (const auto& l : eigenvalues(w)) c += l.imag() > w ? 1 : 0;
        return c;
    };
    std::vector<Complex> found;
    double w0 = w_max / n;
    int c0 = above(w0);
    for (int i = 2; i <= n; ++i) {
        const double w1 = w_max * i / n;
        const int c1 = above(w1);
        if (c1 != c0) {
            double a = w0, b = w1;
            for (int k = 0; k < 60; ++k) {
                const double m = 0.5 * (a + b);
                (above(m) == c0 ? a : b) = m;
            }
            Complex best;
            double gap = 1e300;
            for (const auto& l : eigenvalues(a)) {
                if (std::abs(l.imag() - a) < gap) {
                    gap = std::abs(l.imag() - a);
                    best = l;
                }
            }
            found.push_back(best);
        }
        w0 = w1;
        c0 = c1;
    }
    return found;
}

double damping_of(Complex l) { return -l.real() / std::abs(l); }
double hz_of(Complex l) { return l.imag() / (2.0 * kPi); }

// The branches of the structural modes on a fine speed grid: from the structural eigenvalues,
// each followed to the nearest fixed point at the next speed; lost where none lies within 3% of
// |lambda| (a step of the grid moves a branch by far less).
struct BruteBranches {
    std::vector<double> speed;
    std::vector<std::vector<Complex>> lambda;  // [speed][mode]
    std::vector<std::vector<bool>> alive;
    std::vector<double> lost_at;  // first speed without the branch, or +inf
};

template <typename FixedPoints>
BruteBranches brute_branches(const FixedPoints& fixed_points_at, std::vector<Complex> start, double lo, double hi, double step) {
    BruteBranches b;
    b.lost_at.assign(start.size(), INFINITY);
    std::vector<bool> alive(start.size(), true);
    for (int i = 0; lo + step * i <= hi + 1e-9; ++i) {
        const double U = lo + step * i;
        const auto fp = fixed_points_at(U);
        for (std::size_t j = 0; j < start.size(); ++j) {
            if (!alive[j]) continue;
            double gap = 1e300;
            Complex best;
            for (const auto& l : fp) {
                if (std::abs(l - start[j]) < gap) {
                    gap = std::abs(l - start[j]);
                    best = l;
                }
            }
            if (gap > 0.03 * std::abs(start[j])) {
                alive[j] = false;
                b.lost_at[j] = U;
            } else {
                start[j] = best;
            }
        }
        b.speed.push_back(U);
        b.lambda.push_back(start);
        b.alive.push_back(alive);
    }
    return b;
}

std::vector<Complex> structural_eigenvalues(const structure::SectionOscillator& s) {
    auto l = [](double hz, double zeta) { return 2.0 * kPi * hz * Complex(-zeta, std::sqrt(1.0 - zeta * zeta)); };
    return {l(s.heave_frequency, s.heave_damping), l(s.pitch_frequency, s.pitch_damping)};
}

// The flutter speed of the brute-force branches: the first grid interval in which a living
// branch's damping goes from > 0 to <= 0, then bisection on the speed, the branch followed from
// the lower end by its nearest fixed point.
struct BruteFlutter {
    double speed = 0.0;
    double frequency = 0.0;
    int mode = -1;
};

template <typename FixedPoints>
BruteFlutter brute_flutter(const FixedPoints& fixed_points_at, const BruteBranches& b) {
    for (std::size_t i = 1; i < b.speed.size(); ++i) {
        for (std::size_t j = 0; j < b.lambda[i].size(); ++j) {
            if (!b.alive[i][j] || !(damping_of(b.lambda[i - 1][j]) > 0.0 && damping_of(b.lambda[i][j]) <= 0.0)) continue;
            double lo = b.speed[i - 1], hi = b.speed[i];
            Complex at_lo = b.lambda[i - 1][j];
            for (int k = 0; k < 40; ++k) {
                const double c = 0.5 * (lo + hi);
                Complex best;
                double gap = 1e300;
                for (const auto& l : fixed_points_at(c)) {
                    if (std::abs(l - at_lo) < gap) {
                        gap = std::abs(l - at_lo);
                        best = l;
                    }
                }
                if (damping_of(best) > 0.0) {
                    lo = c;
                    at_lo = best;
                } else {
                    hi = c;
                }
            }
            return {0.5 * (lo + hi), hz_of(at_lo), static_cast<int>(j)};
        }
    }
    return {};
}

auto section_fixed_points(const aero::DeckAerodynamics& deck, const structure::SectionOscillator& s) {
    const double w_max = 2.0 * 2.0 * kPi * std::max(s.heave_frequency, s.pitch_frequency);
    return [&deck, s, w_max](double U) {
        return fixed_points([&](double w) { return section_eigenvalues(deck, s, U, w); }, w_max, 3000);
    };
}

bool has_point(const structure::FlutterPoint& f, double speed, int mode) {
    return std::any_of(f.unconverged.begin(), f.unconverged.end(),
                       [&](const structure::UnconvergedPoint& p) { return p.mode == mode && std::abs(p.speed - speed) < 1e-9; });
}

// The search's two branches against the brute force's at every 16th speed from `first` (every
// 4 m/s on a 0.25 m/s grid): converged where the brute-force branch lives, and then the same
// frequency and damping (1e-9); not within 1 m/s of where a brute-force branch is lost (there its
// 3% rule decides).
void expect_modes_follow_branches(const structure::SectionOscillator& s, const aero::DeckAerodynamics& deck, const BruteBranches& b,
                                  std::size_t first) {
    for (std::size_t i = first; i < b.speed.size(); i += 16) {
        const double U = b.speed[i];
        const auto modes = structure::aeroelastic_modes(s, deck, kRho, U);
        ASSERT_EQ(modes.size(), 2u);
        for (std::size_t j = 0; j < 2; ++j) {
            if (std::abs(U - b.lost_at[j]) < 1.0) continue;
            EXPECT_EQ(modes[j].converged, static_cast<bool>(b.alive[i][j])) << "mode " << j << " at " << U << " m/s";
            if (!b.alive[i][j] || !modes[j].converged) continue;
            EXPECT_NEAR(modes[j].frequency, hz_of(b.lambda[i][j]), 1e-9) << "mode " << j << " at " << U << " m/s";
            EXPECT_NEAR(modes[j].damping, damping_of(b.lambda[i][j]), 1e-9) << "mode " << j << " at " << U << " m/s";
        }
    }
}
}  // namespace

TEST(FlutterSearch, StaticDivergenceBeforeFlutterIsReportedAsSuch) {
    // A soft torsion (0.3 Hz under a 0.8 Hz heave) on the wide plate (C_M' = pi/2 about mid-chord).  At zero frequency the
    // moment per rotation is the static slope, q B^2 C_M' Phi_Ma(inf) with Phi_Ma(inf) = 1 (all of
    // the plate's b_j > 0), and heave adds no stiffness to either equation (K^2 H4*, K^2 A4* -> 0),
    // so the static stiffness [[m w_h^2, -q B C_L'], [0, I w_a^2 - q B^2 C_M']] is singular at
    //     I w_a^2 = q B^2 C_M'   <=>   U_div = sqrt(2 I w_a^2 / (rho B^2 C_M')).
    // C_M' > 0 (nose-up moment growing with nose-up rotation) is what makes it destabilizing.
    const auto deck = wide_plate();
    const auto s = section(0.8, 0.3);
    const double wa = 2.0 * kPi * s.pitch_frequency;
    const double u_div = std::sqrt(2.0 * s.inertia * wa * wa / (kRho * deck.width * deck.width * deck.moment_slope));
    ASSERT_NEAR(u_div, 67.9, 0.05);  // the case meant: inside the range

    // No flutter below it: at every speed up to U_div every fixed point of the brute-force scan
    // is damped, so the first instability is the divergence.
    const auto points_at = section_fixed_points(deck, s);
    for (double U = 5.0; U < u_div; U += 1.0) {
        for (const auto& l : points_at(U)) ASSERT_GT(damping_of(l), 0.0) << "a fixed point is not damped at " << U << " m/s";
    }

    const auto f = structure::flutter_speed(s, deck, kRho, 5.0, 300.0);
    ASSERT_TRUE(f.found);
    EXPECT_EQ(f.kind, structure::Instability::divergence);
    EXPECT_NEAR(f.speed / u_div, 1.0, 1e-9);
    EXPECT_EQ(f.frequency, 0.0);
    EXPECT_EQ(f.mode, 1);  // the pitch equation loses its stiffness
    EXPECT_NEAR(f.divergence_speed / u_div, 1.0, 1e-9);
    EXPECT_EQ(f.divergence_mode, 1);

    // The frequency iteration does not see it coming: it takes the aerodynamic stiffness at the
    // branch's own K > 0, where Re T_Ma(k) < 1, and the brute-force pitch branch still oscillates
    // (about 0.16 Hz, damped) at U_div.  Every branch converged on the way, so nothing is reported
    // unconverged.
    const auto b = brute_branches(points_at, structural_eigenvalues(s), 5.0, u_div, 0.25);
    ASSERT_TRUE(std::isinf(b.lost_at[0]) && std::isinf(b.lost_at[1]));
    EXPECT_TRUE(f.unconverged.empty()) << f.unconverged.size() << " points, the first at " << f.unconverged[0].speed;
}

TEST(FlutterSearch, StaticDivergenceOfASpanIsItsSectionsClosedForm) {
    // The shipped Akashi-like span: its bending and torsion modes share the half-sine shape, so its
    // static stiffness is a section's with 23 t/m, 3.312e6 kg m^2/m and 0.150 Hz torsion, all
    // sections at one speed: U_div = sqrt(2 I w_a^2 / (rho B^2 C_M' Phi_Ma(inf))), Akashi's
    // Phi_Ma(inf) = 1 (b_j = 0.025, 7.098).  Flutter (51.84 m/s) comes first.
    const auto span = config::load_span_file(WINDLOADS_CONFIG_DIR "/spans/akashi_8.yaml");
    const auto c = config::load_structure_file(WINDLOADS_CONFIG_DIR "/structures/akashi_span_modes.yaml");
    const auto system = config::aeroelastic_span(c, span);  // akashi_8: every section at 40 m/s
    const auto& deck = span.sections[0].deck;
    const double wa = 2.0 * kPi * 0.150, B = deck.width;
    const double u_div = std::sqrt(2.0 * 3.312e6 * wa * wa / (span.air_density * B * B * deck.moment_slope));
    const auto f = structure::flutter_speed(system, 20.0, 150.0);
    ASSERT_TRUE(f.found);
    EXPECT_EQ(f.kind, structure::Instability::flutter);
    EXPECT_LT(f.speed, u_div);
    EXPECT_NEAR(f.divergence_speed / u_div, 1.0, 1e-9);
    EXPECT_EQ(f.divergence_mode, 2);  // the torsion mode
}

TEST(FlutterSearch, CloselySpacedModesKeepTheirOwnBranches) {
    // Heave 0.30 Hz, pitch 0.33 Hz on the wide plate: the pitch branch flutters near 23 m/s and
    // comes down onto the heave frequency; the heave branch, more and more damped, is lost near
    // 73 m/s (it meets a spurious low-frequency fixed point of the iteration and both vanish).
    // Nearest-frequency selection from the structural frequencies hands the heave mode the pitch
    // branch's eigenvalue from about 45 m/s on.
    const auto deck = wide_plate();
    const auto s = section(0.30, 0.33);
    const auto points_at = section_fixed_points(deck, s);
    const auto b = brute_branches(points_at, structural_eigenvalues(s), 1.0, 100.0, 0.25);
    ASSERT_TRUE(std::isinf(b.lost_at[1]));
    ASSERT_GT(b.lost_at[0], 60.0);
    ASSERT_LT(b.lost_at[0], 90.0);
    ASSERT_NO_FATAL_FAILURE(expect_modes_follow_branches(s, deck, b, 0));
    // The flutter point, on the default grid and on a coarse one (5 m/s: the branches must be
    // followed between grid speeds, not only at them).
    const auto reference = brute_flutter(points_at, b);
    ASSERT_EQ(reference.mode, 1);
    for (int grid : {200, 19}) {
        const auto f = structure::flutter_speed(s, deck, kRho, 5.0, 100.0, grid);
        ASSERT_TRUE(f.found) << grid;
        EXPECT_EQ(f.kind, structure::Instability::flutter);
        EXPECT_EQ(f.mode, 1);
        EXPECT_NEAR(f.speed, reference.speed, 1e-6 * reference.speed) << grid;
        EXPECT_NEAR(f.frequency, reference.frequency, 1e-6 * reference.frequency) << grid;
    }
}

TEST(FlutterSearch, NearlyEqualFrequenciesAreFollowedThroughTheirVeering) {
    // Pitch 0.298 Hz just under heave 0.300 Hz: the aerodynamic coupling mixes the two modes from
    // the lowest speeds on and their characters exchange (the branch started from heave ends up
    // lightly damped, the one from pitch takes the heave's aerodynamic damping and is lost near
    // 67 m/s).  No flutter: the static divergence (closed form as in the test above) comes first.
    const auto deck = wide_plate();
    const auto s = section(0.300, 0.298);
    const auto points_at = section_fixed_points(deck, s);
    const auto b = brute_branches(points_at, structural_eigenvalues(s), 0.25, 100.0, 0.25);
    ASSERT_TRUE(std::isinf(b.lost_at[0]));
    ASSERT_GT(b.lost_at[1], 55.0);
    ASSERT_NO_FATAL_FAILURE(expect_modes_follow_branches(s, deck, b, 3));
    ASSERT_EQ(brute_flutter(points_at, b).mode, -1);
    const double wa = 2.0 * kPi * s.pitch_frequency;
    const double u_div = std::sqrt(2.0 * s.inertia * wa * wa / (kRho * deck.width * deck.width * deck.moment_slope));
    const auto f = structure::flutter_speed(s, deck, kRho, 5.0, 100.0);
    ASSERT_TRUE(f.found);
    EXPECT_EQ(f.kind, structure::Instability::divergence);
    EXPECT_NEAR(f.speed / u_div, 1.0, 1e-9);
}

TEST(FlutterSearch, AVanishingBranchIsReportedAndNeverACrossing) {
    // One heave mode, heavily damped (30%) and light (5 t/m), under the wide plate.  It cannot
    // flutter: Re T_Lh(k) = 1 - sum a_j k^2 / (b_j^2 + k^2) > 1 - 0.165 - 0.335 > 0 and
    // Im T_Lh(k) = -sum a_j k b_j / (b_j^2 + k^2) < 0, so with C_L' < 0 both K H1* = C_L' Re T_Lh
    // and K^2 H4* = -K C_L' Im T_Lh are negative: the aerodynamic damping -q B K H1*/U and
    // stiffness -q K^2 H4* add to the structure's at every frequency (checked below on a grid).
    // Nor can it diverge: no rotation, no static aerodynamic stiffness.  Its aerodynamic damping
    // grows with U until the branch is overdamped and the frequency iteration has nothing to follow.
    const auto deck = wide_plate();
    structure::ModalStructure m;
    m.force_length = {1.0};
    m.modes.push_back({"heave", 5000.0, 0.3, 0.3, {1.0}, {0.0}});
    const structure::AeroelasticSpan span{m, {deck}, {1.0}, kRho};
    const double mass = 5000.0, wn = 2.0 * kPi * 0.3;
    auto roots = [&](double U, double w) {
        // m l^2 + (c - q B K H1*/U) l + (k - q K^2 H4*) = 0, both roots
        const double B = deck.width, q = 0.5 * kRho * U * U, K = B * w / U;
        const auto fd = aero::equivalent_flutter_derivatives(deck, K / 2.0);
        const double c = 2.0 * mass * 0.3 * wn - q * B * K * fd.H[0] / U, k = mass * wn * wn - q * K * K * fd.H[3];
        const Complex d = std::sqrt(Complex(c * c - 4.0 * mass * k, 0.0));
        return std::array<Complex, 2>{(-c + d) / (2.0 * mass), (-c - d) / (2.0 * mass)};
    };
    for (double U = 5.0; U <= 300.0; U += 5.0) {
        for (double w = 0.01; w < 2.0 * wn; w += 0.01) {
            for (const auto& l : roots(U, w)) ASSERT_LT(l.real(), 0.0) << U << " m/s, w = " << w;
        }
    }
    const auto points_at = [&](double U) { return fixed_points([&](double w) { return roots(U, w); }, 2.0 * wn, 3000); };
    const auto b = brute_branches(points_at, {wn * Complex(-0.3, std::sqrt(1.0 - 0.09))}, 5.0, 300.0, 0.25);
    ASSERT_GT(b.lost_at[0], 50.0);
    ASSERT_LT(b.lost_at[0], 250.0);
    for (double U : {50.0, b.lost_at[0] - 5.0}) {
        const auto modes = structure::aeroelastic_modes(span, U);
        EXPECT_TRUE(modes[0].converged) << U;
    }
    EXPECT_FALSE(structure::aeroelastic_modes(span, b.lost_at[0] + 5.0)[0].converged);

    const auto f = structure::flutter_speed(span, 5.0, 300.0);
    EXPECT_FALSE(f.found) << "reported at " << f.speed << " m/s";
    EXPECT_EQ(f.kind, structure::Instability::none);
    EXPECT_EQ(f.divergence_speed, 0.0);
    for (int i = 0; i <= 200; ++i) {
        const double U = 5.0 + (300.0 - 5.0) * i / 200;
        if (U >= b.lost_at[0] + 0.25) {
            EXPECT_TRUE(has_point(f, U, 0)) << U;
        }
    }
    for (const auto& p : f.unconverged) EXPECT_GE(p.speed, b.lost_at[0] - 0.25);
}

TEST(FlutterSearch, TsurumiSectionFluttersWhereTheBruteForceScanSays) {
    // The shipped Tsurumi section (docs/results.md: 159.86 m/s, 0.609 Hz, torsional).
    const auto deck = test_support::shipped_deck("tsurumi");
    const auto s = *config::load_structure_file(WINDLOADS_CONFIG_DIR "/structures/tsurumi_section.yaml").section;
    const auto points_at = section_fixed_points(deck, s);
    const auto b = brute_branches(points_at, structural_eigenvalues(s), 40.0, 200.0, 0.5);
    const auto reference = brute_flutter(points_at, b);
    ASSERT_EQ(reference.mode, 1);
    const auto f = structure::flutter_speed(s, deck, kRho, 50.0, 300.0);
    ASSERT_TRUE(f.found);
    EXPECT_EQ(f.kind, structure::Instability::flutter);
    EXPECT_EQ(f.mode, 1);
    EXPECT_NEAR(f.speed, reference.speed, 1e-6 * reference.speed);
    EXPECT_NEAR(f.frequency, reference.frequency, 1e-6 * reference.frequency);
    EXPECT_NEAR(f.speed, 159.86, 0.005);
    EXPECT_NEAR(f.frequency, 0.609, 0.0005);
}
