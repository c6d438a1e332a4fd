#include "windloads/aero/thin_airfoil.hpp"

#include <cmath>

namespace windloads::aero {

namespace {
std::complex<double> hankel2(int n, double k) {
    return {std::cyl_bessel_j(static_cast<double>(n), k), -std::cyl_neumann(static_cast<double>(n), k)};
}
}  // namespace

std::complex<double> theodorsen(double k) {
    const std::complex<double> i(0.0, 1.0);
    const auto h1 = hankel2(1, k);
    const auto h0 = hankel2(0, k);
    return h1 / (h1 + i * h0);
}

std::complex<double> sears(double k) {
    const std::complex<double> i(0.0, 1.0);
    const double j0 = std::cyl_bessel_j(0.0, k);
    const double j1 = std::cyl_bessel_j(1.0, k);
    return (j0 - i * j1) * theodorsen(k) + i * j1;
}

std::complex<double> sears_leading_edge(double k) { return sears(k) * std::polar(1.0, -k); }

IndicialFunction wagner_jones() { return IndicialFunction({{0.165, 0.0455}, {0.335, 0.3}}); }

IndicialFunction kussner() { return IndicialFunction({{0.5, 0.13}, {0.5, 1.0}}); }

}  // namespace windloads::aero
