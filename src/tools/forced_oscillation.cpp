#include "tools/forced_oscillation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>

namespace windloads::tools {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

const char* name(ForcedInput input) { return input == ForcedInput::alpha ? "alpha" : "heave"; }

const char* name(aero::MemoryScheme scheme) { return scheme == aero::MemoryScheme::exact ? "exact" : "thesis"; }

const char* name(aero::InputInterpolation interpolation) {
    return interpolation == aero::InputInterpolation::linear ? "linear" : "quadratic";
}

HarmonicFit fit_harmonic(const std::vector<double>& s, const std::vector<double>& y, double k) {
    if (s.size() != y.size() || s.size() < 3) throw std::invalid_argument("harmonic fit needs >= 3 samples");
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Eigen::Vector3d basis(std::cos(k * s[i]), std::sin(k * s[i]), 1.0);
        normal += basis * basis.transpose();
        rhs += basis * y[i];
    }
    const Eigen::Vector3d c = normal.ldlt().solve(rhs);
    // a cos + b sin = A cos(ks + phi) with a = A cos(phi), b = -A sin(phi)
    return {std::hypot(c[0], c[1]), std::atan2(-c[1], c[0]), c[2]};
}

std::complex<double> reference_response(const aero::DeckAerodynamics& deck, ForcedInput input, bool lift, double k) {
    if (input == ForcedInput::alpha) {
        return lift ? deck.lift_slope * deck.lift_alpha.frequency_response(k)
                    : deck.moment_slope * deck.moment_alpha.frequency_response(k);
    }
    const double heave_scale = 2.0 / deck.width;  // hdot/U = (2/B) z'(s)
    return heave_scale * (lift ? deck.lift_slope * deck.lift_heave.frequency_response(k)
                               : deck.moment_slope * deck.moment_heave.frequency_response(k));
}

aero::SectionParameters case_parameters(const ForcedOscillationCase& c) {
    aero::SectionParameters p;
    p.deck = c.deck;
    p.mean_wind_speed = c.mean_wind_speed;
    p.air_density = c.air_density;
    p.scheme = c.scheme;
    p.interpolation = c.interpolation;
    p.thesis.step = c.step;
    p.thesis.memory_length = c.thesis_memory_length;
    return p;
}

ForcedOscillationPlan plan_forced_oscillation(const ForcedOscillationCase& c) {
    const double k = c.reduced_frequency;
    if (!(k > 0.0) || !(c.step > 0.0)) throw std::invalid_argument("forced oscillation needs k > 0 and ds > 0");
    // Slowest decaying term among the functions this input drives (b = 0 terms have no memory).
    double slowest = std::numeric_limits<double>::infinity();
    for (const auto* f : c.input == ForcedInput::alpha
                             ? std::vector<const aero::IndicialFunction*>{&c.deck.lift_alpha, &c.deck.moment_alpha}
                             : std::vector<const aero::IndicialFunction*>{&c.deck.lift_heave, &c.deck.moment_heave}) {
        for (int j = 0; j < f->term_count(); ++j) {
            if (f->term(j).b > 0.0) slowest = std::min(slowest, f->term(j).b);
        }
    }
    ForcedOscillationPlan plan;
    plan.transient = c.scheme == aero::MemoryScheme::exact ? std::min(10.0 / slowest, 3000.0)
                                                           : c.thesis_memory_length + c.step;
    if (!std::isfinite(plan.transient)) plan.transient = 0.0;
    const double period = 2.0 * kPi / k;
    const double periods = std::max(4.0, std::ceil(100.0 / period));
    plan.first_fit = static_cast<long>(std::ceil(plan.transient / c.step));
    plan.total = plan.first_fit + static_cast<long>(std::llround(periods * period / c.step));
    return plan;
}

ForcedOscillationResult analyse_forced_oscillation(const ForcedOscillationCase& c, const std::vector<double>& lift,
                                                   const std::vector<double>& moment, double dynamic_pressure,
                                                   double history_length) {
    const auto plan = plan_forced_oscillation(c);
    if (lift.size() < static_cast<std::size_t>(plan.total) || moment.size() < lift.size()) {
        throw std::invalid_argument("forced oscillation: " + std::to_string(plan.total) + " steps needed, got " +
                                    std::to_string(lift.size()));
    }
    const double k = c.reduced_frequency;
    const double qB = dynamic_pressure * c.deck.width;
    ForcedOscillationResult result;
    result.transient = plan.transient;
    std::vector<double> s_fit, lift_fit, moment_fit;
    for (long n = 0; n < plan.total; ++n) {
        const double s = static_cast<double>(n) * c.step;
        const auto i = static_cast<std::size_t>(n);
        if (s < history_length) result.history.push_back({s, std::cos(k * s), lift[i], moment[i]});
        if (n >= plan.first_fit) {
            s_fit.push_back(s);
            lift_fit.push_back(lift[i] / qB);
            moment_fit.push_back(moment[i] / (qB * c.deck.width));
        }
    }
    result.lift = fit_harmonic(s_fit, lift_fit, k);
    result.moment = fit_harmonic(s_fit, moment_fit, k);
    result.lift_reference = reference_response(c.deck, c.input, true, k);
    result.moment_reference = reference_response(c.deck, c.input, false, k);
    return result;
}

ForcedOscillationResult run_forced_oscillation(const ForcedOscillationCase& c, double history_length) {
    const aero::SectionModel model(case_parameters(c));
    const auto plan = plan_forced_oscillation(c);
    const double k = c.reduced_frequency;
    const double B = c.deck.width;
    const double U = c.mean_wind_speed;
    std::vector<double> lift, moment;
    lift.reserve(static_cast<std::size_t>(plan.total));
    moment.reserve(static_cast<std::size_t>(plan.total));
    aero::SectionState state = model.initial_state();
    for (long n = 0; n < plan.total; ++n) {
        const double s = static_cast<double>(n) * c.step;
        aero::SectionInput in;
        in.time = s * B / (2.0 * U);
        if (c.input == ForcedInput::alpha) {
            in.alpha = std::cos(k * s);
            in.alphadot = -k * (2.0 * U / B) * std::sin(k * s);
        } else {
            in.hdot = U * (2.0 / B) * std::cos(k * s);  // z'(s) = cos(k s)
        }
        const auto loads = model.step(state, in);
        if (!loads.valid()) throw std::runtime_error("forced oscillation: the model rejected step " + std::to_string(n));
        lift.push_back(loads.self_excited.lift);
        moment.push_back(loads.self_excited.moment);
    }
    return analyse_forced_oscillation(c, lift, moment, model.dynamic_pressure(), history_length);
}

}  // namespace windloads::tools
