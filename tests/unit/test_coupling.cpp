#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "aero/state_codec.hpp"
#include "config/structure.hpp"
#include "structure/coupling.hpp"
#include "structure/flutter.hpp"
#include "test_support.hpp"

using namespace windloads;

namespace {
structure::SectionOscillator tsurumi_like() {
    return *config::load_structure_file(WINDLOADS_CONFIG_DIR "/structures/tsurumi_section.yaml").section;
}

std::vector<structure::StepRecord> simulate(double U, double dt, double seconds, structure::Coupling scheme) {
    aero::SectionParameters p;
    p.deck = test_support::shipped_deck("tsurumi");
    p.mean_wind_speed = U;
    structure::InProcessLoads loads({p});
    structure::CouplingSettings s;
    s.scheme = scheme;
    s.time_step = dt;
    s.steps = static_cast<long long>(std::llround(seconds / dt));
    structure::OscillatorState x;
    x.alpha = 0.01;
    return structure::run_coupled({tsurumi_like()}, {0.0}, {x}, loads, s);
}

double late_amplitude(const std::vector<structure::StepRecord>& h, double after) {
    double a = 0.0;
    for (const auto& r : h) {
        if (r.time > after) a = std::max(a, std::abs(r.state[0].alpha));
    }
    return a;
}

structure::DecayEstimate pitch_decay(const std::vector<structure::StepRecord>& h) {
    std::vector<double> t, a;
    for (const auto& r : h) {
        t.push_back(r.time);
        a.push_back(r.state[0].alpha);
    }
    return structure::decay_damping(t, a, 20.0);
}
}  // namespace

TEST(Newmark, FreeOscillatorKeepsItsEnergyAndPeriod) {
    structure::SectionOscillator s;
    s.mass = 2.0;
    s.heave_frequency = 0.5;
    s.heave_damping = 0.0;
    s.pitch_damping = 0.0;
    structure::OscillatorState x;
    x.h = 1.0;
    x = structure::with_accelerations(s, x, 0.0, 0.0);
    const double dt = 0.01, w = 2.0 * 3.14159265358979 * 0.5;
    double t = 0.0;
    for (int n = 0; n < 400; ++n) {  // two periods
        x = structure::newmark_step(s, x, dt, 0.0, 0.0);
        t += dt;
    }
    // average acceleration: no amplitude error; period error (w dt)^2 / 12
    EXPECT_NEAR(std::hypot(x.h, x.hdot / w), 1.0, 1e-12);
    EXPECT_NEAR(x.h, std::cos(w * t * (1.0 - w * w * dt * dt / 12.0)), 2e-5);
}

namespace {
// Free vibration of m u'' + k u = 0 (w = 1 rad/s) from u = 1 for `steps` steps: the final u and
// the largest |u| over the last period.
std::pair<double, double> free_vibration(const structure::NewmarkParameters& p, double dt, long steps) {
    double u = 1.0, v = 0.0, a = -1.0, peak = 0.0;
    for (long n = 0; n < steps; ++n) {
        structure::newmark_dof(1.0, 0.0, 1.0, dt, 0.0, 0.0, u, v, a, p);
        if (static_cast<double>(steps - n) * dt < 2.0 * 3.14159265358979323846) peak = std::max(peak, std::hypot(u, v));
    }
    return {u, peak};
}
}  // namespace

TEST(Newmark, GeneralizedAlphaDampsWhatTheStepCannotResolveAndStaysSecondOrder) {
    const auto ga = structure::NewmarkParameters::generalized_alpha(0.8);
    // The frequencies far above 1/dt: each step multiplies the amplitude by the spectral radius,
    // which falls towards rho_inf (0.930, 0.835, 0.808, 0.802 at w dt = 10, 100, 1000, 10^4 from
    // the amplification matrix of the scheme); average acceleration keeps it at 1.
    auto decay_per_step = [](const structure::NewmarkParameters& p) {
        double u = 1.0, v = 0.0, a = -1e6;  // w = 1000 rad/s, dt = 1 s
        double first = 0.0, last = 0.0;
        for (int n = 0; n < 600; ++n) {
            structure::newmark_dof(1.0, 0.0, 1e6, 1.0, 0.0, 0.0, u, v, a, p);
            const double size = std::hypot(u, v / 1000.0);
            if (n == 99) first = size;
            if (n == 599) last = size;
        }
        return std::pow(last / first, 1.0 / 500.0);
    };
    EXPECT_GT(decay_per_step(ga), 0.8);
    EXPECT_LT(decay_per_step(ga), 0.81);
    EXPECT_NEAR(decay_per_step(structure::NewmarkParameters{}), 1.0, 1e-3);
    // Well resolved (w dt = 0.05): almost no damping over 40 periods, unlike the high frequencies;
    // average acceleration (rho_inf = 1) none at all.
    const auto [u_ga, peak_ga] = free_vibration(ga, 0.05, static_cast<long>(40 * 2 * 3.14159265358979323846 / 0.05));
    EXPECT_GT(peak_ga, 0.99);
    EXPECT_LT(peak_ga, 1.0 + 1e-9);
    const auto [u_aa, peak_aa] = free_vibration(structure::NewmarkParameters::generalized_alpha(1.0), 0.05, 1000);
    EXPECT_NEAR(peak_aa, 1.0, 1e-9);
    // Second order: halving the step quarters the error at t = 10 s.
    const double exact = std::cos(10.0);
    const double e1 = std::abs(free_vibration(ga, 0.1, 100).first - exact);
    const double e2 = std::abs(free_vibration(ga, 0.05, 200).first - exact);
    EXPECT_NEAR(e1 / e2, 4.0, 0.5);
    (void)u_ga;
    (void)u_aa;
}

TEST(Coupling, GeneralizedAlphaCouplingMatchesNewmarkForAResolvedResponse) {
    // 150 m/s, dt 0.01 s (w dt ~ 0.04 for the torsion mode): the numerical damping of rho_inf =
    // 0.9 is negligible there, so the response is Newmark's to within 1% over 30 s.
    aero::SectionParameters p;
    p.deck = test_support::shipped_deck("tsurumi");
    p.mean_wind_speed = 150.0;
    auto run = [&](const structure::NewmarkParameters& integrator) {
        structure::InProcessLoads loads({p});
        structure::CouplingSettings s;
        s.time_step = 0.01;
        s.steps = 3000;
        s.integrator = integrator;
        structure::ModalState x;
        x.q = {0.0, 0.01};
        return structure::run_coupled(structure::independent_sections({tsurumi_like()}), {0.0}, x, loads, s);
    };
    const auto newmark = run({}), ga = run(structure::NewmarkParameters::generalized_alpha(0.9));
    double peak = 0.0, worst = 0.0;
    for (std::size_t n = 0; n < newmark.size(); ++n) {
        peak = std::max(peak, std::abs(newmark[n].state[0].alpha));
        worst = std::max(worst, std::abs(ga[n].state[0].alpha - newmark[n].state[0].alpha));
    }
    EXPECT_LT(worst, 0.01 * peak);
    EXPECT_GT(worst, 0.0);  // and it is another scheme
}

TEST(Coupling, ImplicitConvergesInFewIterationsWhereExplicitDrifts) {
    // 150 m/s, 94% of the flutter speed, time step 0.05 s: the explicit coupling (loads one step
    // late) adds damping that is not there; the implicit one reproduces its own fine-step answer.
    const auto reference = simulate(150.0, 0.01, 60.0, structure::Coupling::implicit_aitken);
    const auto implicit = simulate(150.0, 0.05, 60.0, structure::Coupling::implicit_aitken);
    const auto explicit_run = simulate(150.0, 0.05, 60.0, structure::Coupling::explicit_staggered);
    int most = 0;
    double mean = 0.0;
    for (const auto& r : implicit) {
        most = std::max(most, r.iterations);
        mean += r.iterations;
    }
    mean /= static_cast<double>(implicit.size());
    EXPECT_LE(most, 10);
    EXPECT_LE(mean, 6.0);
    const double ref = late_amplitude(reference, 50.0);
    EXPECT_NEAR(late_amplitude(implicit, 50.0) / ref, 1.0, 0.05);
    EXPECT_LT(late_amplitude(explicit_run, 50.0), 0.1 * ref) << "the explicit coupling should have drifted";
}

TEST(Flutter, TimeDomainOnsetMatchesTheFrequencyDomainFlutterSpeed) {
    const auto deck = test_support::shipped_deck("tsurumi");
    const auto s = tsurumi_like();
    const auto fd = structure::flutter_speed(s, deck, 1.225, 50.0, 300.0);
    ASSERT_TRUE(fd.found);
    EXPECT_EQ(fd.mode, 1);  // torsional flutter
    // Time domain at 3% below and above: damping from the free decay, zero crossing by
    // linear interpolation, within 2% of the frequency-domain speed.
    const double below = 0.97 * fd.speed, above = 1.03 * fd.speed;
    const auto d_below = pitch_decay(simulate(below, 0.01, 80.0, structure::Coupling::implicit_aitken));
    const auto d_above = pitch_decay(simulate(above, 0.01, 80.0, structure::Coupling::implicit_aitken));
    ASSERT_GT(d_below.damping, 0.0);
    ASSERT_LT(d_above.damping, 0.0);
    const double onset = below + (above - below) * d_below.damping / (d_below.damping - d_above.damping);
    EXPECT_NEAR(onset / fd.speed, 1.0, 0.02);
    EXPECT_NEAR(d_below.frequency / fd.frequency, 1.0, 0.05);
    // and the modal damping itself, at one speed
    const auto modes = structure::aeroelastic_modes(s, deck, 1.225, below);
    EXPECT_NEAR(d_below.damping, modes[1].damping, 0.1 * modes[1].damping);
}

TEST(Decay, AStaticOffsetDoesNotBiasTheDamping) {
    // A deck under mean wind oscillates about its deflected position.
    const double zeta = 0.004, f = 0.14, w = 2.0 * 3.14159265358979323846 * f, wd = w * std::sqrt(1.0 - zeta * zeta);
    std::vector<double> t, x;
    for (int n = 0; n < 30000; ++n) {
        t.push_back(0.01 * n);
        x.push_back(0.05 + 0.01 * std::exp(-zeta * w * t.back()) * std::cos(wd * t.back()));
    }
    const auto d = structure::decay_damping(t, x, 10.0);
    EXPECT_NEAR(d.damping, zeta, 0.01 * zeta);
    EXPECT_NEAR(d.frequency, wd / (2.0 * 3.14159265358979323846), 1e-3 * f);
}

TEST(Checkpoint, StateRoundTripsExactlyAndRefusesAForeignOne) {
    aero::SectionParameters p;
    p.deck = test_support::shipped_deck("akashi");
    p.mean_wind_speed = 30.0;
    const aero::SectionModel model(p);
    auto state = model.initial_state();
    for (int n = 0; n < 100; ++n) {
        aero::SectionInput in;
        in.time = 0.01 * n;
        in.alpha = 0.01 * std::sin(0.3 * n);
        in.w = std::cos(0.2 * n);
        model.step(state, in);
    }
    const auto print = aero::state_fingerprint(p);
    const auto bytes = aero::encode_state(state, print, 99);
    std::int64_t step = 0;
    const auto back = aero::decode_state(bytes, print, step);
    EXPECT_EQ(step, 99);
    EXPECT_TRUE(test_support::same_bits(back, state));
    auto other = p;
    other.mean_wind_speed = 31.0;
    EXPECT_THROW(aero::decode_state(bytes, aero::state_fingerprint(other), step), aero::CheckpointError);
    auto cut = bytes;
    cut.pop_back();
    EXPECT_THROW(aero::decode_state(cut, print, step), aero::CheckpointError);
}

namespace {
// Records the iteration of every exchange, passing the loads of the models in this process.
class Recording : public structure::LoadProvider {
public:
    explicit Recording(std::vector<aero::SectionParameters> p) : inner_(std::move(p)) {}
    std::vector<structure::SectionForce> exchange(long long step, int iteration, double time,
                                                  const std::vector<structure::SectionKinematics>& motion) override {
        iterations.push_back(iteration);
        return inner_.exchange(step, iteration, time, motion);
    }
    void commit(long long step) override { inner_.commit(step); }
    std::vector<int> iterations;

private:
    structure::InProcessLoads inner_;
};

aero::SectionParameters tsurumi_at(double U, aero::InitialHistory h = aero::InitialHistory::rest) {
    aero::SectionParameters p;
    p.deck = test_support::shipped_deck("tsurumi");
    p.mean_wind_speed = U;
    p.initial_history = h;
    return p;
}

structure::CouplingSettings settings_for(const std::vector<aero::SectionParameters>& p, long long steps) {
    structure::CouplingSettings s;
    s.steps = steps;
    s.sections = p;
    for (std::size_t i = 0; i < p.size(); ++i) s.section_ids.push_back(static_cast<int>(i) + 1);
    return s;
}

// Tsurumi with moment_alpha as windloads-fit fits Theodorsen's plate with apparent mass up to
// K = 8 (fast lags: Phi(0) = -3.397e8).
aero::SectionParameters fast_lag_section(double U) {
    auto p = tsurumi_at(U);
    p.deck.moment_alpha = aero::IndicialFunction(
        {{0.169172177, 0.05406501908}, {0.259443531, 0.273264978}, {-61367368.81, 20446.89174}, {401085552.4, 133625.8279}});
    return p;
}

std::string stop_message(const std::function<void()>& run) {
    try {
        run();
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(Coupling, ADisplacedStructureStartsHeldFromTheSteadyHistoryUnlessAskedForRest) {
    structure::OscillatorState x;
    x.alpha = 0.01;
    const auto rest_params = std::vector<aero::SectionParameters>{tsurumi_at(120.0)};
    const auto steady_params = std::vector<aero::SectionParameters>{tsurumi_at(120.0, aero::InitialHistory::steady)};
    Recording held(rest_params), steady(steady_params), rest(rest_params), still(rest_params);
    auto s = settings_for(rest_params, 300);
    const auto a = structure::run_coupled({tsurumi_like()}, {0.0}, {x}, held, s);
    const auto b = structure::run_coupled({tsurumi_like()}, {0.0}, {x}, steady, settings_for(steady_params, 300));
    EXPECT_EQ(held.iterations.front(), structure::kHeldStartIteration);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t n = 0; n < a.size(); ++n) {  // a held start is the steady start, bit for bit
        ASSERT_TRUE(test_support::same_bits(a[n].force[0].moment, b[n].force[0].moment)) << n;
        ASSERT_TRUE(test_support::same_bits(a[n].state[0].alpha, b[n].state[0].alpha)) << n;
    }
    s.initial_history = aero::InitialHistory::rest;
    const auto c = structure::run_coupled({tsurumi_like()}, {0.0}, {x}, rest, s);
    EXPECT_EQ(rest.iterations.front(), 0);
    EXPECT_GT(std::abs(c[0].force[0].lift - a[0].force[0].lift), 0.1 * std::abs(a[0].force[0].lift));  // the indicial step
    // An undisplaced structure: a plain explicit step (held and rest agree there).
    structure::run_coupled({tsurumi_like()}, {0.0}, {structure::OscillatorState{}}, still, settings_for(rest_params, 10));
    EXPECT_EQ(still.iterations.front(), 0);
}

// Issue 14: a deck fitted with fast lags, started from rest with a displacement, computed an
// enormous load and stopped a step later with "a section flagged its load invalid".
TEST(Coupling, AFastLagDeckStartedFromRestStopsNamingThePartAndThePhi0) {
    const std::vector<aero::SectionParameters> p{fast_lag_section(171.0)};
    structure::OscillatorState x;
    x.alpha = 0.01;
    auto s = settings_for(p, 500);
    s.initial_history = aero::InitialHistory::rest;
    structure::InProcessLoads from_rest(p);
    const std::string message = stop_message([&] { structure::run_coupled({tsurumi_like()}, {0.0}, {x}, from_rest, s); });
    for (const char* words : {"step 0: section 1: implausible load: self-excited moment ", "beyond 1000",
                              "Likeliest cause: an input step on a function with a large Phi(0): moment_alpha Phi(0) = -3.397e+08",
                              "started from rest", "--initial-history steady", "windloads-fit --max-weight"}) {
        EXPECT_NE(message.find(words), std::string::npos) << words << "\n" << message;
    }
    // The same deck held at its displacement: no stop, and the response stays a small oscillation.
    s.initial_history = aero::InitialHistory::steady;
    structure::InProcessLoads held(p);
    const auto h = structure::run_coupled({tsurumi_like()}, {0.0}, {x}, held, s);
    ASSERT_EQ(h.size(), 500u);
    EXPECT_LT(late_amplitude(h, 0.0), 0.0102);
}

namespace {
// Loads from a script: the self-excited moment of step n is moment(n); everything else 0.
class Scripted : public structure::LoadProvider {
public:
    explicit Scripted(std::function<double(long long)> moment) : moment_(std::move(moment)) {}
    std::vector<structure::SectionForce> exchange(long long step, int, double, const std::vector<structure::SectionKinematics>&) override {
        structure::SectionForce f;
        f.moment = f.moment_self_excited = moment_(step);
        return {f};
    }
    void commit(long long) override {}

private:
    std::function<double(long long)> moment_;
};
}  // namespace

TEST(Coupling, AnImplausibleLoadSaysWhetherItJumpedOrGrew) {
    const std::vector<aero::SectionParameters> p{fast_lag_section(171.0)};
    const double qBB = 0.5 * 1.225 * 171.0 * 171.0 * 38.0 * 38.0;
    auto s = settings_for(p, 400);
    s.scheme = structure::Coupling::explicit_staggered;
    structure::OscillatorState x;  // undisplaced: the loads alone decide
    // A jump at step 100, from a plausible coefficient 0.5 to 2e4.
    Scripted jump([&](long long n) { return (n < 100 ? 0.5 : 2e4) * qBB; });
    const std::string jumped = stop_message([&] { structure::run_coupled({tsurumi_like()}, {0.0}, {x}, jump, s); });
    EXPECT_NE(jumped.find("step 100: section 1: implausible load: self-excited moment"), std::string::npos) << jumped;
    EXPECT_NE(jumped.find("an input step on a function with a large Phi(0): moment_alpha Phi(0) = -3.397e+08"), std::string::npos)
        << jumped;
    EXPECT_NE(jumped.find("The input jumped at this step"), std::string::npos) << jumped;
    // Growth by 5% a step from 0.01: past 1000 at step 236, never a jump.
    Scripted growth([&](long long n) { return 0.01 * std::pow(1.05, static_cast<double>(n)) * qBB; });
    const std::string grew = stop_message([&] { structure::run_coupled({tsurumi_like()}, {0.0}, {x}, growth, s); });
    EXPECT_NE(grew.find("step 236: section 1: implausible load: self-excited moment"), std::string::npos) << grew;
    EXPECT_NE(grew.find("Likeliest cause: a diverging response"), std::string::npos) << grew;
    EXPECT_EQ(grew.find("Phi(0)"), std::string::npos) << grew;
}

TEST(Coupling, AMotionTheModelRejectsStopsNamingTheStatusAndTheDivergence) {
    // Tsurumi well above its flutter speed (160 m/s): the rotation grows past a turn.
    const std::vector<aero::SectionParameters> p{tsurumi_at(300.0)};
    structure::InProcessLoads loads(p);
    structure::OscillatorState x;
    x.alpha = 0.01;
    const std::string message =
        stop_message([&] { structure::run_coupled({tsurumi_like()}, {0.0}, {x}, loads, settings_for(p, 20000)); });
    for (const char* words : {"section 1 flagged its load invalid: implausible input", "(16)",
                              "Likeliest cause: a diverging response", "from 0.01 rad at the start",
                              "The largest part of the last committed load: self-excited"}) {
        EXPECT_NE(message.find(words), std::string::npos) << words << "\n" << message;
    }
}
