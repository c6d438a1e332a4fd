#include "structure/section_oscillator.hpp"

#include <cmath>
#include <stdexcept>

namespace windloads::structure {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

NewmarkParameters NewmarkParameters::generalized_alpha(double rho_inf) {
    if (!(rho_inf >= 0.0 && rho_inf <= 1.0)) throw std::invalid_argument("generalized-alpha: rho_inf in [0, 1] needed");
    NewmarkParameters p;
    p.alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
    p.alpha_f = rho_inf / (rho_inf + 1.0);
    p.gamma = 0.5 - p.alpha_m + p.alpha_f;
    p.beta = 0.25 * (1.0 - p.alpha_m + p.alpha_f) * (1.0 - p.alpha_m + p.alpha_f);
    return p;
}

void newmark_dof(double m, double c, double k, double dt, double f_old, double f_new, double& u, double& v, double& a,
                 const NewmarkParameters& p) {
    const double u_pred = u + dt * v + dt * dt * (0.5 - p.beta) * a;
    const double v_pred = v + dt * (1.0 - p.gamma) * a;
    // m a_(n+1-am) + c v_(n+1-af) + k u_(n+1-af) = f_(n+1-af), solved for a_(n+1); with
    // alpha_m = alpha_f = 0 it is Newmark's (f_new - c v_pred - k u_pred) / (m + gamma dt c + beta dt^2 k).
    const double am = p.alpha_m, af = p.alpha_f;
    const double rhs = (1.0 - af) * f_new + af * f_old - am * m * a - c * ((1.0 - af) * v_pred + af * v) - k * ((1.0 - af) * u_pred + af * u);
    const double a_new = rhs / ((1.0 - am) * m + (1.0 - af) * p.gamma * dt * c + (1.0 - af) * p.beta * dt * dt * k);
    u = u_pred + p.beta * dt * dt * a_new;
    v = v_pred + p.gamma * dt * a_new;
    a = a_new;
}

OscillatorState newmark_step(const SectionOscillator& s, const OscillatorState& x, double dt, double lift, double moment,
                             const NewmarkParameters& p) {
    if (p.alpha_m != 0.0 || p.alpha_f != 0.0) throw std::invalid_argument("generalized-alpha needs the loads at t: use the modal structure");
    OscillatorState y = x;
    const double wh = 2.0 * kPi * s.heave_frequency, wa = 2.0 * kPi * s.pitch_frequency;
    newmark_dof(s.mass, 2.0 * s.mass * s.heave_damping * wh, s.mass * wh * wh, dt, 0.0, lift, y.h, y.hdot, y.hddot, p);
    newmark_dof(s.inertia, 2.0 * s.inertia * s.pitch_damping * wa, s.inertia * wa * wa, dt, 0.0, moment, y.alpha, y.alphadot,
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
