#include "aero/flutter_derivatives.hpp"

#include <stdexcept>

namespace windloads::aero {

FlutterDerivatives equivalent_flutter_derivatives(const DeckAerodynamics& deck, double k) {
    if (!(k > 0.0)) throw std::invalid_argument("flutter derivatives need a reduced frequency k > 0");
    const double K = 2.0 * k;
    const auto lift_heave = deck.lift_slope * deck.lift_heave.frequency_response(k) / K;           // H1* - i H4*
    const auto lift_alpha = deck.lift_slope * deck.lift_alpha.frequency_response(k) / (K * K);     // H3* + i H2*
    const auto moment_heave = deck.moment_slope * deck.moment_heave.frequency_response(k) / K;     // A1* - i A4*
    const auto moment_alpha = deck.moment_slope * deck.moment_alpha.frequency_response(k) / (K * K);  // A3* + i A2*
    FlutterDerivatives fd;
    fd.reduced_frequency = k;
    fd.H = {lift_heave.real(), lift_alpha.imag(), lift_alpha.real(), -lift_heave.imag()};
    fd.A = {moment_heave.real(), moment_alpha.imag(), moment_alpha.real(), -moment_heave.imag()};
    return fd;
}

}  // namespace windloads::aero
