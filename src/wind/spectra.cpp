#include "windloads/wind/spectra.hpp"

#include <cmath>

namespace windloads::wind {

double spectral_density(SpectrumModel model, Component c, double sigma, double L, double U, double f) {
    const double n = f * L / U;
    const double scale = 4.0 * sigma * sigma * L / U;
    if (model == SpectrumModel::kaimal) return scale / std::pow(1.0 + 6.0 * n, 5.0 / 3.0);
    if (c == Component::u) return scale / std::pow(1.0 + 70.8 * n * n, 5.0 / 6.0);
    return scale * (1.0 + 755.2 * n * n) / std::pow(1.0 + 283.2 * n * n, 11.0 / 6.0);
}

double davenport_coherence(double decay, double f, double distance, double U) {
    return std::exp(-decay * f * std::abs(distance) / U);
}

}  // namespace windloads::wind
