#include "structure/flutter.hpp"

#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "aero/flutter_derivatives.hpp"

namespace windloads::structure {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Eigenvalues of the aeroelastic system with the derivatives taken at circular frequency w.
Eigen::VectorXcd eigenvalues_at(const SectionOscillator& s, const aero::DeckAerodynamics& deck, double rho, double U, double w) {
    const double B = deck.width;
    const double q = 0.5 * rho * U * U;
    const double K = B * w / U;
    const auto fd = aero::equivalent_flutter_derivatives(deck, K / 2.0);
    const auto& H = fd.H;
    const auto& A = fd.A;
    const double wh = 2.0 * kPi * s.heave_frequency, wa = 2.0 * kPi * s.pitch_frequency;
    Eigen::Matrix2d M, C, Kst;
    M << s.mass, 0.0, 0.0, s.inertia;
    // structural minus aerodynamic damping and stiffness, unknowns (h, a)
    C << 2.0 * s.mass * s.heave_damping * wh - q * B * K * H[0] / U, -q * B * K * H[1] * B / U,
        -q * B * B * K * A[0] / U, 2.0 * s.inertia * s.pitch_damping * wa - q * B * B * K * A[1] * B / U;
    Kst << s.mass * wh * wh - q * B * K * K * H[3] / B, -q * B * K * K * H[2],
        -q * B * B * K * K * A[3] / B, s.inertia * wa * wa - q * B * B * K * K * A[2];
    Eigen::Matrix4d Sys = Eigen::Matrix4d::Zero();
    const Eigen::Matrix2d Minv = M.inverse();
    Sys.topRightCorner<2, 2>() = Eigen::Matrix2d::Identity();
    Sys.bottomLeftCorner<2, 2>() = -Minv * Kst;
    Sys.bottomRightCorner<2, 2>() = -Minv * C;
    return Eigen::EigenSolver<Eigen::Matrix4d>(Sys).eigenvalues();
}
}  // namespace

std::vector<ModalDamping> aeroelastic_modes(const SectionOscillator& s, const aero::DeckAerodynamics& deck, double rho,
                                            double U) {
    std::vector<ModalDamping> modes;
    for (double f0 : {s.heave_frequency, s.pitch_frequency}) {
        double w = 2.0 * kPi * f0;
        ModalDamping m;
        for (int it = 0; it < 200; ++it) {
            const auto ev = eigenvalues_at(s, deck, rho, U, w);
            // the eigenvalue with positive imaginary part closest to the current frequency
            std::complex<double> best;
            double gap = 1e300;
            for (int i = 0; i < ev.size(); ++i) {
                if (ev[i].imag() <= 0.0) continue;
                const double g = std::abs(ev[i].imag() - w);
                if (g < gap) {
                    gap = g;
                    best = ev[i];
                }
            }
            if (gap == 1e300) break;
            const double w_new = best.imag();
            m.frequency = w_new / (2.0 * kPi);
            m.damping = -best.real() / std::abs(best);
            if (std::abs(w_new - w) < 1e-12 * w) {
                m.converged = true;
                break;
            }
            w = 0.5 * (w + w_new);  // damped fixed point: converges where a plain one oscillates
        }
        modes.push_back(m);
    }
    return modes;
}

FlutterPoint flutter_speed(const SectionOscillator& s, const aero::DeckAerodynamics& deck, double rho, double lo, double hi,
                           int grid) {
    FlutterPoint result;
    auto damping = [&](double U, int mode) { return aeroelastic_modes(s, deck, rho, U)[static_cast<std::size_t>(mode)].damping; };
    double prev_U = lo;
    std::vector<double> prev{damping(lo, 0), damping(lo, 1)};
    for (int i = 1; i <= grid; ++i) {
        const double U = lo + (hi - lo) * i / grid;
        const std::vector<double> now{damping(U, 0), damping(U, 1)};
        for (int mode = 0; mode < 2; ++mode) {
            if (prev[static_cast<std::size_t>(mode)] > 0.0 && now[static_cast<std::size_t>(mode)] <= 0.0) {
                double a = prev_U, b = U;
                for (int k = 0; k < 60; ++k) {
                    const double c = 0.5 * (a + b);
                    (damping(c, mode) > 0.0 ? a : b) = c;
                }
                const double Uf = 0.5 * (a + b);
                if (!result.found || Uf < result.speed) {
                    result.speed = Uf;
                    result.mode = mode;
                    result.frequency = aeroelastic_modes(s, deck, rho, Uf)[static_cast<std::size_t>(mode)].frequency;
                    result.found = true;
                }
            }
        }
        if (result.found) return result;
        prev = now;
        prev_U = U;
    }
    return result;
}

}  // namespace windloads::structure

namespace windloads::structure {

DecayEstimate decay_damping(const std::vector<double>& t, const std::vector<double>& x, double skip) {
    // The extrema (parabola through the three samples around each), then the half swings between
    // successive ones: |x_k - x_k-1| / 2 does not see a static offset (a deck under mean wind
    // oscillates about its deflected shape, not about zero).
    std::vector<double> at, value;
    for (std::size_t i = 1; i + 1 < x.size(); ++i) {
        if (t[i] < skip) continue;
        const bool peak = (x[i] > x[i - 1] && x[i] >= x[i + 1]) || (x[i] < x[i - 1] && x[i] <= x[i + 1]);
        if (!peak) continue;
        const double a = 0.5 * (x[i + 1] + x[i - 1]) - x[i], b = 0.5 * (x[i + 1] - x[i - 1]);
        const double shift = a != 0.0 ? -b / (2.0 * a) : 0.0;
        at.push_back(t[i] + shift * (t[i + 1] - t[i]));
        value.push_back(a != 0.0 ? x[i] - b * b / (4.0 * a) : x[i]);
    }
    std::vector<double> times, logs;
    for (std::size_t k = 1; k < at.size(); ++k) {
        const double swing = 0.5 * std::abs(value[k] - value[k - 1]);
        if (swing > 0.0) {
            times.push_back(0.5 * (at[k] + at[k - 1]));
            logs.push_back(std::log(swing));
        }
    }
    DecayEstimate e;
    e.extrema = static_cast<int>(at.size());
    if (times.size() < 4) return e;
    double st = 0, sl = 0, stt = 0, stl = 0;
    const double n = static_cast<double>(times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
        st += times[i];
        sl += logs[i];
        stt += times[i] * times[i];
        stl += times[i] * logs[i];
    }
    const double slope = (n * stl - st * sl) / (n * stt - st * st);  // = -sigma
    e.frequency = 0.5 * (n - 1.0) / (times.back() - times.front());  // extrema come every half period
    const double w = 2.0 * kPi * e.frequency;
    e.damping = -slope / std::sqrt(slope * slope + w * w);
    return e;
}

}  // namespace windloads::structure
