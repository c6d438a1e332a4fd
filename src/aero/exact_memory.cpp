#include "windloads/aero/exact_memory.hpp"

#include <cmath>

namespace windloads::aero {

namespace {
struct Moments {
    double m0, m1, m2;  // M_m(z) = z ∫_0^1 e^{-z(1-u)} u^m du
};

Moments moments(double z) {
    Moments m;
    m.m0 = -std::expm1(-z);
    if (z < 1.0) {
        // M_m = z m! sum_n (-z)^n / (n + m + 1)!; 24 terms leave < 1e-24 relative for z < 1.
        double term1 = 1.0 / 2.0;  // (-z)^0 / 2!
        double term2 = 1.0 / 6.0;  // (-z)^0 / 3!
        double s1 = 0.0, s2 = 0.0;
        for (int n = 0; n < 24; ++n) {
            s1 += term1;
            s2 += term2;
            term1 *= -z / (n + 3);
            term2 *= -z / (n + 4);
        }
        m.m1 = z * s1;
        m.m2 = 2.0 * z * s2;
    } else {
        m.m1 = 1.0 - m.m0 / z;
        m.m2 = 1.0 - 2.0 * m.m1 / z;
    }
    return m;
}
}  // namespace

ExponentialStepWeights exponential_step_weights(const ExponentialTerm& term, double step, double previous_step,
                                                InputInterpolation interpolation) {
    ExponentialStepWeights w;
    if (term.b == 0.0) return w;  // constant term: no memory, y stays 0
    const double z = term.b * step;
    const Moments m = moments(z);
    w.decay = std::exp(-z);
    if (interpolation == InputInterpolation::linear || !(previous_step > 0.0)) {
        w.weight_old = term.a * (m.m0 - m.m1);
        w.weight_new = term.a * m.m1;
        return w;
    }
    const double r = previous_step / step;
    w.weight_previous = term.a * (m.m2 - m.m1) / (r * (r + 1.0));
    w.weight_old = term.a * (r * m.m0 + (1.0 - r) * m.m1 - m.m2) / r;
    w.weight_new = term.a * (m.m2 + r * m.m1) / (1.0 + r);
    return w;
}

StepWeights step_weights(const IndicialFunction& phi, double step, double previous_step,
                         InputInterpolation interpolation) {
    StepWeights weights{};
    for (int j = 0; j < phi.term_count(); ++j) {
        weights[static_cast<std::size_t>(j)] = exponential_step_weights(phi.term(j), step, previous_step, interpolation);
    }
    return weights;
}

}  // namespace windloads::aero
