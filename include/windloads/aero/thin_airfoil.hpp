// Classical thin-airfoil references (MODEL.md "Thin flat plate"), in half-chord reduced frequency k.
#pragma once

#include <complex>

#include "windloads/aero/indicial_function.hpp"

namespace windloads::aero {

// Theodorsen's C(k) = H1(k) / (H1(k) + i H0(k)), Hn = J_n - i Y_n (Hankel, second kind).
std::complex<double> theodorsen(double k);
// Sears' function about mid-chord: S(k) = (J0(k) - i J1(k)) C(k) + i J1(k).
std::complex<double> sears(double k);

// R.T. Jones' approximation of Wagner's function: 1 - 0.165 e^{-0.0455 s} - 0.335 e^{-0.3 s}.
IndicialFunction wagner_jones();
// Küssner's function, two terms, s in semichords: 1 - 0.5 e^{-0.13 s} - 0.5 e^{-s}.
IndicialFunction kussner();

}  // namespace windloads::aero
