#include "structure/coupling.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace windloads::structure {

InProcessLoads::InProcessLoads(std::vector<aero::SectionParameters> sections) {
    for (auto& p : sections) {
        models_.emplace_back(std::move(p));
        states_.push_back(models_.back().initial_state());
    }
    last_trial_.resize(models_.size());
}

std::vector<SectionForce> InProcessLoads::exchange(long long, int iteration, double time,
                                                   const std::vector<SectionKinematics>& motion) {
    std::vector<SectionForce> out;
    for (std::size_t i = 0; i < models_.size(); ++i) {
        const aero::SectionInput in{time, motion[i].h, motion[i].hdot, motion[i].alpha, motion[i].alphadot, 0.0, 0.0};
        const auto l = iteration == 0 ? models_[i].step(states_[i], in) : models_[i].trial(states_[i], in);
        if (!l.valid()) throw std::runtime_error("section " + std::to_string(i) + ": the model rejected the motion");
        if (iteration > 0) last_trial_[i] = in;
        out.push_back({l.total.lift, l.total.moment});
    }
    return out;
}

void InProcessLoads::commit(long long) {
    for (std::size_t i = 0; i < models_.size(); ++i) models_[i].step(states_[i], last_trial_[i]);
}

namespace {
std::vector<double> unknowns(const std::vector<OscillatorState>& x) {
    std::vector<double> v;
    for (const auto& s : x) v.insert(v.end(), {s.h, s.hdot, s.alpha, s.alphadot});
    return v;
}

std::vector<SectionKinematics> kinematics(const std::vector<double>& v, const std::vector<double>& static_angles) {
    std::vector<SectionKinematics> k;
    for (std::size_t i = 0; i < static_angles.size(); ++i) {
        k.push_back({v[4 * i], v[4 * i + 1], static_angles[i] + v[4 * i + 2], v[4 * i + 3]});
    }
    return k;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
    return s;
}

std::vector<OscillatorState> advance(const std::vector<SectionOscillator>& structure, const std::vector<OscillatorState>& x,
                                     double dt, const std::vector<SectionForce>& f) {
    std::vector<OscillatorState> y;
    for (std::size_t i = 0; i < x.size(); ++i) y.push_back(newmark_step(structure[i], x[i], dt, f[i].lift, f[i].moment));
    return y;
}
}  // namespace

std::vector<StepRecord> run_coupled(const std::vector<SectionOscillator>& structure, const std::vector<double>& static_angles,
                                    std::vector<OscillatorState> x, LoadProvider& loads, const CouplingSettings& s) {
    if (structure.size() != x.size() || structure.size() != static_angles.size()) {
        throw std::invalid_argument("one oscillator, static angle and initial state per section");
    }
    const double dt = s.time_step;
    std::vector<StepRecord> history;
    auto force = loads.exchange(0, 0, 0.0, kinematics(unknowns(x), static_angles));
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = with_accelerations(structure[i], x[i], force[i].lift, force[i].moment);
    history.push_back({0.0, x, force, 1});

    for (long long n = 1; n < s.steps; ++n) {
        const double t = static_cast<double>(n) * dt;
        // The explicit step, also the implicit predictor: the structure moved by the last loads.
        auto predicted = advance(structure, x, dt, force);
        if (s.scheme == Coupling::explicit_staggered) {
            force = loads.exchange(n, 0, t, kinematics(unknowns(predicted), static_angles));
            x = predicted;
            history.push_back({t, x, force, 1});
            continue;
        }
        std::vector<double> v = unknowns(predicted), r_prev;
        double omega = s.initial_relaxation;
        bool converged = false;
        int i = 1;
        for (; i <= s.max_iterations; ++i) {
            const auto trial_force = loads.exchange(n, i, t, kinematics(v, static_angles));
            const auto moved = advance(structure, x, dt, trial_force);
            const auto v_new = unknowns(moved);
            std::vector<double> r(v.size());
            for (std::size_t k = 0; k < v.size(); ++k) r[k] = v_new[k] - v[k];
            if (std::sqrt(dot(r, r)) <= s.tolerance * (std::sqrt(dot(v_new, v_new)) + 1e-12)) {
                loads.commit(n);
                x = moved;
                force = trial_force;
                converged = true;
                break;
            }
            if (!r_prev.empty()) {  // Aitken: omega_i = -omega_{i-1} r_{i-1}.(r_i - r_{i-1}) / |r_i - r_{i-1}|^2
                std::vector<double> d(r.size());
                for (std::size_t k = 0; k < r.size(); ++k) d[k] = r[k] - r_prev[k];
                const double dd = dot(d, d);
                if (dd > 0.0) omega = -omega * dot(r_prev, d) / dd;
            }
            for (std::size_t k = 0; k < v.size(); ++k) v[k] += omega * r[k];
            r_prev = r;
        }
        if (!converged) {
            throw std::runtime_error("step " + std::to_string(n) + ": no convergence in " + std::to_string(s.max_iterations) +
                                     " iterations");
        }
        history.push_back({t, x, force, i});
    }
    return history;
}

}  // namespace windloads::structure
