#include "structure/section_oscillator.hpp"

#include <cmath>

namespace windloads::structure {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

void newmark_dof(double m, double c, double k, double dt, double f, double& u, double& v, double& a, const NewmarkParameters& p) {
    const double u_pred = u + dt * v + dt * dt * (0.5 - p.beta) * a;
    const double v_pred = v + dt * (1.0 - p.gamma) * a;
    const double a_new = (f - c * v_pred - k * u_pred) / (m + p.gamma * dt * c + p.beta * dt * dt * k);
    u = u_pred + p.beta * dt * dt * a_new;
    v = v_pred + p.gamma * dt * a_new;
    a = a_new;
}

OscillatorState newmark_step(const SectionOscillator& s, const OscillatorState& x, double dt, double lift, double moment,
                             const NewmarkParameters& p) {
    OscillatorState y = x;
    const double wh = 2.0 * kPi * s.heave_frequency, wa = 2.0 * kPi * s.pitch_frequency;
    newmark_dof(s.mass, 2.0 * s.mass * s.heave_damping * wh, s.mass * wh * wh, dt, lift, y.h, y.hdot, y.hddot, p);
    newmark_dof(s.inertia, 2.0 * s.inertia * s.pitch_damping * wa, s.inertia * wa * wa, dt, moment, y.alpha, y.alphadot,
                y.alphaddot, p);
    return y;
}

OscillatorState with_accelerations(const SectionOscillator& s, OscillatorState x, double lift, double moment) {
    const double wh = 2.0 * kPi * s.heave_frequency, wa = 2.0 * kPi * s.pitch_frequency;
    x.hddot = lift / s.mass - 2.0 * s.heave_damping * wh * x.hdot - wh * wh * x.h;
    x.alphaddot = moment / s.inertia - 2.0 * s.pitch_damping * wa * x.alphadot - wa * wa * x.alpha;
    return x;
}

}  // namespace windloads::structure
