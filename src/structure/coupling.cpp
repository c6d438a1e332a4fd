#include "structure/coupling.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace windloads::structure {

InProcessLoads::InProcessLoads(std::vector<aero::SectionParameters> sections, GustAt gust) : gust_(std::move(gust)) {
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
        double u = 0.0, w = 0.0;
        if (gust_) gust_(i, time, u, w);
        const aero::SectionInput in{time, motion[i].h, motion[i].hdot, motion[i].alpha, motion[i].alphadot, u, w};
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
// The interface unknowns of the implicit iteration: every section's h, h', alpha, alpha'.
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

void split(const std::vector<SectionForce>& f, std::vector<double>& lift, std::vector<double>& moment) {
    lift.clear();
    moment.clear();
    for (const auto& x : f) {
        lift.push_back(x.lift);
        moment.push_back(x.moment);
    }
}

ModalState advance(const ModalStructure& structure, const ModalState& x, double dt, const std::vector<SectionForce>& f,
                   const NewmarkParameters& p) {
    std::vector<double> lift, moment;
    split(f, lift, moment);
    return newmark_step(structure, x, dt, lift, moment, p);
}

StepRecord record(const ModalStructure& structure, double t, const ModalState& x, const std::vector<SectionForce>& f, int iterations) {
    return {t, section_states(structure, x), f, iterations, x.q};
}
}  // namespace

std::vector<StepRecord> run_coupled(const std::vector<SectionOscillator>& structure, const std::vector<double>& static_angles,
                                    std::vector<OscillatorState> initial, LoadProvider& loads, const CouplingSettings& settings) {
    if (structure.size() != initial.size()) throw std::invalid_argument("one oscillator and initial state per section");
    return run_coupled(independent_sections(structure), static_angles, independent_state(initial), loads, settings);
}

std::vector<StepRecord> run_coupled(const ModalStructure& structure, const std::vector<double>& static_angles, ModalState x,
                                    LoadProvider& loads, const CouplingSettings& s) {
    std::vector<StepRecord> history;
    run_coupled(structure, static_angles, std::move(x), loads, s, history);
    return history;
}

void run_coupled(const ModalStructure& structure, const std::vector<double>& static_angles, ModalState x, LoadProvider& loads,
                 const CouplingSettings& s, std::vector<StepRecord>& history) {
    check(structure);
    if (structure.sections() != static_angles.size() || x.q.size() != structure.modes.size()) {
        throw std::invalid_argument("one static angle per section and one initial coordinate per mode");
    }
    x.qdot.resize(x.q.size(), 0.0);
    x.qddot.resize(x.q.size(), 0.0);
    const double dt = s.time_step;
    history.clear();
    auto force = loads.exchange(0, 0, 0.0, kinematics(unknowns(section_states(structure, x)), static_angles));
    {
        std::vector<double> lift, moment;
        split(force, lift, moment);
        x = with_accelerations(structure, x, lift, moment);
    }
    history.push_back(record(structure, 0.0, x, force, 1));

    for (long long n = 1; n < s.steps; ++n) {
        const double t = static_cast<double>(n) * dt;
        // The explicit step, also the implicit predictor: the structure moved by the last loads.
        auto predicted = advance(structure, x, dt, force, s.integrator);
        if (s.scheme == Coupling::explicit_staggered) {
            force = loads.exchange(n, 0, t, kinematics(unknowns(section_states(structure, predicted)), static_angles));
            x = predicted;
            history.push_back(record(structure, t, x, force, 1));
            continue;
        }
        std::vector<double> v = unknowns(section_states(structure, predicted)), r_prev;
        double omega = s.initial_relaxation;
        bool converged = false;
        int i = 1;
        for (; i <= s.max_iterations; ++i) {
            const auto trial_force = loads.exchange(n, i, t, kinematics(v, static_angles));
            const auto moved = advance(structure, x, dt, trial_force, s.integrator);
            const auto v_new = unknowns(section_states(structure, moved));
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
        history.push_back(record(structure, t, x, force, i));
    }
}

}  // namespace windloads::structure
