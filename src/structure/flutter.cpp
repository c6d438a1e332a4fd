#include "structure/flutter.hpp"

#include <cmath>
#include <complex>

#include <Eigen/Eigenvalues>

#include "windloads/aero/flutter_derivatives.hpp"

namespace windloads::structure {

ModalAerodynamics modal_aerodynamics(const AeroelasticSpan& span, double U, double w) {
    const auto& st = span.structure;
    const auto n = static_cast<Eigen::Index>(st.modes.size());
    ModalAerodynamics a{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
    for (std::size_t i = 0; i < st.sections(); ++i) {
        const auto& deck = span.decks[i];
        const double Ui = U * span.speed_ratio[i], B = deck.width, q = 0.5 * span.air_density * Ui * Ui;
        const double k = B * w / Ui;  // K = B w / U
        const auto fd = aero::equivalent_flutter_derivatives(deck, k / 2.0);
        const auto& H = fd.H;
        const auto& A = fd.A;
        Eigen::Matrix2d Ca, Ka;  // (lift, moment) per (h', a') and per (h, a), Scanlan's form
        Ca << q * B * k * H[0] / Ui, q * B * k * H[1] * B / Ui, q * B * B * k * A[0] / Ui, q * B * B * k * A[1] * B / Ui;
        Ka << q * B * k * k * H[3] / B, q * B * k * k * H[2], q * B * B * k * k * A[3] / B, q * B * B * k * k * A[2];
        Eigen::MatrixXd Phi(2, n);
        for (Eigen::Index j = 0; j < n; ++j) {
            Phi(0, j) = st.modes[static_cast<std::size_t>(j)].heave[i];
            Phi(1, j) = st.modes[static_cast<std::size_t>(j)].pitch[i];
        }
        a.damping += st.force_length[i] * Phi.transpose() * Ca * Phi;
        a.stiffness += st.force_length[i] * Phi.transpose() * Ka * Phi;
    }
    return a;
}

namespace {
constexpr double kPi = 3.14159265358979323846;

// Eigenvalues of the aeroelastic system with the derivatives taken at circular frequency w:
// M q'' + (C - C_aero(w)) q' + (K - K_aero(w)) q = 0, as a 2n x 2n first-order system.
Eigen::VectorXcd eigenvalues_at(const AeroelasticSpan& span, double U, double w) {
    const auto& st = span.structure;
    const auto n = static_cast<Eigen::Index>(st.modes.size());
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n), C = M, K = M;
    for (Eigen::Index j = 0; j < n; ++j) {
        const auto& m = st.modes[static_cast<std::size_t>(j)];
        const double wj = 2.0 * kPi * m.frequency_hz;
        M(j, j) = m.generalized_mass;
        C(j, j) = 2.0 * m.generalized_mass * m.damping * wj;
        K(j, j) = m.generalized_mass * wj * wj;
    }
    const auto aero = modal_aerodynamics(span, U, w);
    C -= aero.damping;
    K -= aero.stiffness;
    Eigen::MatrixXd Sys = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    const Eigen::MatrixXd Minv = M.inverse();
    Sys.topRightCorner(n, n) = Eigen::MatrixXd::Identity(n, n);
    Sys.bottomLeftCorner(n, n) = -Minv * K;
    Sys.bottomRightCorner(n, n) = -Minv * C;
    return Eigen::EigenSolver<Eigen::MatrixXd>(Sys).eigenvalues();
}
}  // namespace

AeroelasticSpan section_span(const SectionOscillator& s, const aero::DeckAerodynamics& deck, double air_density) {
    return {independent_sections({s}), {deck}, {1.0}, air_density};
}

std::vector<ModalDamping> aeroelastic_modes(const AeroelasticSpan& span, double U) {
    std::vector<ModalDamping> modes;
    for (const auto& mode : span.structure.modes) {
        double w = 2.0 * kPi * mode.frequency_hz;
        ModalDamping m;
        for (int it = 0; it < 200; ++it) {
            const auto ev = eigenvalues_at(span, U, w);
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

std::vector<ModalDamping> aeroelastic_modes(const SectionOscillator& s, const aero::DeckAerodynamics& deck, double rho,
                                            double U) {
    return aeroelastic_modes(section_span(s, deck, rho), U);
}

FlutterPoint flutter_speed(const AeroelasticSpan& span, double lo, double hi, int grid) {
    FlutterPoint result;
    const std::size_t n = span.structure.modes.size();
    auto damping = [&](double U, std::size_t mode) { return aeroelastic_modes(span, U)[mode].damping; };
    auto all = [&](double U) {
        std::vector<double> d;
        for (const auto& m : aeroelastic_modes(span, U)) d.push_back(m.damping);
        return d;
    };
    double prev_U = lo;
    std::vector<double> prev = all(lo);
    for (int i = 1; i <= grid; ++i) {
        const double U = lo + (hi - lo) * i / grid;
        const std::vector<double> now = all(U);
        for (std::size_t mode = 0; mode < n; ++mode) {
            if (prev[mode] > 0.0 && now[mode] <= 0.0) {
                double a = prev_U, b = U;
                for (int k = 0; k < 60; ++k) {
                    const double c = 0.5 * (a + b);
                    (damping(c, mode) > 0.0 ? a : b) = c;
                }
                const double Uf = 0.5 * (a + b);
                if (!result.found || Uf < result.speed) {
                    result.speed = Uf;
                    result.mode = static_cast<int>(mode);
                    result.frequency = aeroelastic_modes(span, Uf)[mode].frequency;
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

FlutterPoint flutter_speed(const SectionOscillator& s, const aero::DeckAerodynamics& deck, double rho, double lo, double hi,
                           int grid) {
    return flutter_speed(section_span(s, deck, rho), lo, hi, grid);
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
