#include "windloads/aero/flutter_derivatives.hpp"

#include <stdexcept>

namespace windloads::aero {

FlutterDerivatives flutter_derivatives(const SelfExcitedResponses& t, double lift_slope, double moment_slope, double k) {
    if (!(k > 0.0)) throw std::invalid_argument("flutter derivatives need a reduced frequency k > 0");
    const double K = 2.0 * k;
    const auto lift_heave = lift_slope * t.lift_heave / K;               // H1* - i H4*
    const auto lift_alpha = lift_slope * t.lift_alpha / (K * K);         // H3* + i H2*
    const auto moment_heave = moment_slope * t.moment_heave / K;         // A1* - i A4*
    const auto moment_alpha = moment_slope * t.moment_alpha / (K * K);   // A3* + i A2*
    FlutterDerivatives fd;
    fd.reduced_frequency = k;
    fd.H = {lift_heave.real(), lift_alpha.imag(), lift_alpha.real(), -lift_heave.imag()};
    fd.A = {moment_heave.real(), moment_alpha.imag(), moment_alpha.real(), -moment_heave.imag()};
    return fd;
}

SelfExcitedResponses responses_from_derivatives(const FlutterDerivatives& fd, double lift_slope, double moment_slope) {
    if (lift_slope == 0.0 || moment_slope == 0.0) throw std::invalid_argument("C_L' and C_M' must not be 0");
    const double K = 2.0 * fd.reduced_frequency;
    using C = std::complex<double>;
    return {C(fd.H[2], fd.H[1]) * (K * K) / lift_slope, C(fd.H[0], -fd.H[3]) * K / lift_slope,
            C(fd.A[2], fd.A[1]) * (K * K) / moment_slope, C(fd.A[0], -fd.A[3]) * K / moment_slope};
}

FlutterDerivatives equivalent_flutter_derivatives(const DeckAerodynamics& deck, double k) {
    const SelfExcitedResponses t{deck.lift_alpha.frequency_response(k), deck.lift_heave.frequency_response(k),
                                 deck.moment_alpha.frequency_response(k), deck.moment_heave.frequency_response(k)};
    return flutter_derivatives(t, deck.lift_slope, deck.moment_slope, k);
}

}  // namespace windloads::aero
