// Turbulence spectra and spanwise coherence (MODEL.md "Turbulence for the gust generator").
// One-sided power spectral densities in Hz: the integral over f > 0 is the variance sigma^2.
#pragma once

namespace windloads::wind {

enum class Component { u, w };
enum class SpectrumModel { von_karman, kaimal };

// von Kármán, ESDU / IEC 61400-1 form, n = f L / U:
//   S_u = 4 sigma^2 (L/U) / (1 + 70.8 n^2)^(5/6)
//   S_w = 4 sigma^2 (L/U) (1 + 755.2 n^2) / (1 + 283.2 n^2)^(11/6)
// Kaimal, IEC 61400-1 form (same for u and w with their own L):
//   S = 4 sigma^2 (L/U) / (1 + 6 n)^(5/3)
double spectral_density(SpectrumModel model, Component c, double sigma, double length_scale, double mean_speed,
                        double frequency);

// Davenport's root-coherence between two points dy apart: exp(-C f dy / U).
double davenport_coherence(double decay, double frequency, double distance, double mean_speed);

}  // namespace windloads::wind
