// Classical thin-airfoil references (MODEL.md "Thin flat plate"), in half-chord reduced frequency k.
#pragma once

#include <complex>

#include "windloads/aero/indicial_function.hpp"

namespace windloads::aero {

// Theodorsen's C(k) = H1(k) / (H1(k) + i H0(k)), Hn = J_n - i Y_n (Hankel, second kind).
std::complex<double> theodorsen(double k);
// Sears' function about mid-chord: S(k) = (J0(k) - i J1(k)) C(k) + i J1(k).
std::complex<double> sears(double k);
// Sears' function for a gust referred to the leading edge, S(k) e^{-i k}: the convected gust
// w(s - x/b) reaches the leading edge (x = -b) k semichords of phase before mid-chord.  Küssner's
// psi(s) counts s from the gust front's arrival at the leading edge, so T_psi(k) approximates this
// one, not S(k) (whose phase it misses by k).
std::complex<double> sears_leading_edge(double k);

// R.T. Jones' approximation of Wagner's function: 1 - 0.165 e^{-0.0455 s} - 0.335 e^{-0.3 s}.
IndicialFunction wagner_jones();
// Küssner's function, two terms, s in semichords: 1 - 0.5 e^{-0.13 s} - 0.5 e^{-s}.
IndicialFunction kussner();

}  // namespace windloads::aero
