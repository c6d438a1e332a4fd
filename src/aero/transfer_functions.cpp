#include "windloads/aero/transfer_functions.hpp"

#include <cmath>
#include <stdexcept>

namespace windloads::aero {

namespace {
void check_frequency(double k) {
    if (!(std::isfinite(k) && k >= 0.0)) throw std::invalid_argument("a transfer function needs a finite reduced frequency k >= 0");
}
}  // namespace

MotionTransfer motion_transfer(const SectionParameters& p, double k) {
    check_frequency(k);
    if (!p.self_excited) return {};
    const auto& d = p.deck;
    return {d.lift_slope * d.lift_alpha.frequency_response(k), d.lift_slope * d.lift_heave.frequency_response(k),
            d.moment_slope * d.moment_alpha.frequency_response(k), d.moment_slope * d.moment_heave.frequency_response(k)};
}

GustTransfer gust_transfer(const SectionParameters& p, double k) {
    check_frequency(k);
    const auto& d = p.deck;
    // The functions the model puts w/U through (section_model.cpp: Wagner-type, eq. 5.13, the
    // deck's Phi_Lh, Phi_Mh; Küssner-type its psi_Lw, psi_Mw).
    const bool kussner = p.gust_admittance == GustAdmittance::kussner_type;
    if (kussner && (!d.lift_gust || !d.moment_gust)) {
        throw std::invalid_argument("Küssner-type gust admittance needs the deck's lift_gust and moment_gust functions");
    }
    const IndicialFunction& lift = kussner ? *d.lift_gust : d.lift_heave;
    const IndicialFunction& moment = kussner ? *d.moment_gust : d.moment_heave;
    const auto c = d.static_coefficients.at(p.static_angle);
    const auto slope = d.static_coefficients.slopes_at(p.static_angle);
    GustTransfer t;
    t.lift_w = d.lift_slope * lift.frequency_response(k);
    t.moment_w = d.moment_slope * moment.frequency_response(k);
    if (p.along_wind_gust_terms) {  // q (1 + u/U)^2 ≈ q (1 + 2 u/U): no memory
        t.drag_u = 2.0 * c.drag;
        t.lift_u = 2.0 * c.lift;
        t.moment_u = 2.0 * c.moment;
    }
    if (p.vertical_gust_drag_terms) {  // inflow angle beta ≈ w/U turns drag and lift (eq. 5.7 linearised)
        t.drag_w = slope.drag + c.lift;
        t.lift_w -= c.drag;
    }
    return t;
}

}  // namespace windloads::aero
