// Equivalent flutter derivatives of the indicial model (MODEL.md; thesis 4.f.2 with the sign of
// H4* as in its eq. 5.21, not 5.22).  With K = 2k = B omega / U:
//
//     K   (H1* - i H4*) = C_L' T_Lh(k)        K^2 (H3* + i H2*) = C_L' T_La(k)
//     K   (A1* - i A4*) = C_M' T_Mh(k)        K^2 (A3* + i A2*) = C_M' T_Ma(k)
//
// so that L = q B [K H1* hdot/U + K H2* B alphadot/U + K^2 H3* alpha + K^2 H4* h/B] and the same
// for M with A* and q B^2 (Scanlan's form, lift positive down, h positive down).  These four
// lines, both ways, live here and nowhere else.
#pragma once

#include <array>
#include <complex>

#include "windloads/aero/deck.hpp"

namespace windloads::aero {

struct FlutterDerivatives {
    double reduced_frequency = 0.0;  // k = omega B / (2U)
    std::array<double, 4> H{};       // H1*..H4*  (H[0] is H1*)
    std::array<double, 4> A{};       // A1*..A4*
};

// The frequency responses T(k) of the four self-excited functions at one k.
struct SelfExcitedResponses {
    std::complex<double> lift_alpha, lift_heave, moment_alpha, moment_heave;
};

// Responses -> derivatives, and back (the inverse needs C_L', C_M' != 0).
FlutterDerivatives flutter_derivatives(const SelfExcitedResponses& t, double lift_slope, double moment_slope,
                                       double reduced_frequency);
SelfExcitedResponses responses_from_derivatives(const FlutterDerivatives& fd, double lift_slope, double moment_slope);

FlutterDerivatives equivalent_flutter_derivatives(const DeckAerodynamics& deck, double reduced_frequency);

}  // namespace windloads::aero
