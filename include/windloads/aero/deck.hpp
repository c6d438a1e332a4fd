// The aerodynamic description of one deck cross-section (MODEL.md, thesis V.c and VII.c).
#pragma once

#include <optional>
#include <string>

#include "windloads/aero/indicial_function.hpp"
#include "windloads/aero/static_coefficients.hpp"

namespace windloads::aero {

struct DeckAerodynamics {
    std::string name;
    double width = 1.0;         // B [m]
    double lift_slope = 0.0;    // C_L' = dC_L/dalpha [1/rad], lift positive down (Akashi -1.192)
    double moment_slope = 0.0;  // C_M' = dC_M/dalpha [1/rad], nose-up (Akashi 0.307)

    // Self-excited indicial functions, fitted with the slopes above (thesis eq. 5.10).
    IndicialFunction lift_alpha;    // Phi_La: lift from the rotation
    IndicialFunction lift_heave;    // Phi_Lh: lift from (hdot + w)/U (Wagner-type, eq. 5.13)
    IndicialFunction moment_alpha;  // Phi_Ma
    IndicialFunction moment_heave;  // Phi_Mh

    // Optional Küssner-type gust functions (psi(0) = 0): when given and selected, w/U goes
    // through them instead of through Phi_Lh, Phi_Mh.
    std::optional<IndicialFunction> lift_gust;    // psi_Lw
    std::optional<IndicialFunction> moment_gust;  // psi_Mw

    StaticCoefficients static_coefficients;
};

// Throws std::invalid_argument when B <= 0 or a slope is not finite.
void check_deck(const DeckAerodynamics& deck);

}  // namespace windloads::aero
