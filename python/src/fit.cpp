// windloads.fit_indicial_functions / fit_indicial_function: the windloads-fit engine
// (fit::fit_deck, fit::fit_indicial_function[_auto]) on arrays.
#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "common.hpp"
#include "windloads/fit/indicial_fit.hpp"

namespace windloads::python {

namespace {

py::dict fit_result(const fit::FunctionFit& f) {
    py::dict d;
    d["function"] = f.function;
    d["terms"] = f.terms;
    d["rss"] = f.rss;
    d["rms"] = f.rms;
    d["max_abs"] = f.max_abs;
    d["bic"] = f.bic;
    return d;
}

// Rows of an (n, 4) array of derivatives.
DoubleArray derivative_table(const py::handle& value, const char* name, py::ssize_t n) {
    auto a = numbers_argument(value, name);
    if (a.ndim() != 2 || a.shape(0) != n || a.shape(1) != 4) {
        throw py::value_error(std::string(name) + ": expected an array of shape (" + std::to_string(n) +
                              ", 4) (one row of " + name + "1*.." + name + "4* per frequency)");
    }
    require_finite(a, name, "flutter derivatives must be finite");
    return a;
}

// None: no bound; a number must be > 0 and finite.
fit::FitBounds bounds_of(const std::optional<double>& max_rate, const std::optional<double>& max_phi0,
                         const std::optional<double>& max_weight) {
    fit::FitBounds b;
    auto take = [](const std::optional<double>& v, const char* name, double& into) {
        if (!v) return;
        if (!(std::isfinite(*v) && *v > 0.0)) throw py::value_error(std::string(name) + ": expected a bound > 0 (or None: no bound)");
        into = *v;
    };
    take(max_rate, "max_rate", b.max_rate);
    take(max_phi0, "max_phi0", b.max_phi0);
    take(max_weight, "max_weight", b.max_weight);
    if (b.phi0_bounded() && b.weight_bounded()) {
        throw py::value_error("max_phi0 and max_weight: give one of them (|a_j| < A bounds |Phi(0)| by 1 + n A)");
    }
    return b;
}

py::dict fit_deck(const py::handle& k_value, const py::handle& H_value, const py::handle& A_value, double lift_slope,
                  double moment_slope, int terms, const std::optional<double>& max_rate, const std::optional<double>& max_phi0,
                  const std::optional<double>& max_weight) {
    const auto bounds = bounds_of(max_rate, max_phi0, max_weight);
    const auto k = vector_argument(k_value, "k");
    require_finite(k, "k", "reduced frequencies must be finite");
    const auto H = derivative_table(H_value, "H", k.shape(0));
    const auto A = derivative_table(A_value, "A", k.shape(0));
    if (terms < 0 || terms > 4) throw py::value_error("terms: expected 1..4, or 0 to choose per function");
    std::vector<aero::FlutterDerivatives> measured(static_cast<std::size_t>(k.shape(0)));
    for (py::ssize_t i = 0; i < k.shape(0); ++i) {
        auto& m = measured[static_cast<std::size_t>(i)];
        m.reduced_frequency = k.at(i);
        for (py::ssize_t j = 0; j < 4; ++j) {
            m.H[static_cast<std::size_t>(j)] = H.at(i, j);
            m.A[static_cast<std::size_t>(j)] = A.at(i, j);
        }
    }
    fit::DeckFit f;
    {
        py::gil_scoped_release release;
        f = fit::fit_deck(measured, lift_slope, moment_slope, terms, bounds);
    }
    py::dict out;
    out["lift_alpha"] = fit_result(f.lift_alpha);
    out["lift_heave"] = fit_result(f.lift_heave);
    out["moment_alpha"] = fit_result(f.moment_alpha);
    out["moment_heave"] = fit_result(f.moment_heave);
    return out;
}

py::dict fit_one(const py::handle& k_value, const py::handle& T_value, int terms, const std::optional<double>& max_rate,
                 const std::optional<double>& max_phi0, const std::optional<double>& max_weight) {
    const auto bounds = bounds_of(max_rate, max_phi0, max_weight);
    const auto k = vector_argument(k_value, "k");
    require_finite(k, "k", "reduced frequencies must be finite");
    const auto T = py::array_t<std::complex<double>, py::array::c_style | py::array::forcecast>::ensure(T_value);
    if (!T || T.ndim() != 1 || T.shape(0) != k.shape(0)) {
        PyErr_Clear();
        throw py::value_error("T: expected a 1-D array of " + std::to_string(k.shape(0)) + " complex values (as many as k)");
    }
    if (terms < 0 || terms > 4) throw py::value_error("terms: expected 1..4, or 0 to choose by Schwarz's criterion");
    std::vector<double> kv(k.data(), k.data() + k.shape(0));
    std::vector<std::complex<double>> tv(T.data(), T.data() + T.shape(0));
    for (std::size_t i = 0; i < tv.size(); ++i) {
        if (!std::isfinite(tv[i].real()) || !std::isfinite(tv[i].imag())) {
            throw py::value_error("T[" + std::to_string(i) + "] is not finite: every response must be finite");
        }
    }
    fit::FunctionFit f;
    {
        py::gil_scoped_release release;
        f = terms == 0 ? fit::fit_indicial_function_auto(kv, tv, 4, bounds) : fit::fit_indicial_function(kv, tv, terms, bounds);
    }
    return fit_result(f);
}

}  // namespace

void init_fit(py::module_& m) {
    m.def("_fit_deck", &fit_deck, py::arg("k"), py::arg("H"), py::arg("A"), py::arg("lift_slope"), py::arg("moment_slope"),
          py::arg("terms") = 0, py::arg("max_rate") = py::none(), py::arg("max_phi0") = py::none(),
          py::arg("max_weight") = py::none());
    m.def("_fit_function", &fit_one, py::arg("k"), py::arg("T"), py::arg("terms") = 0, py::arg("max_rate") = py::none(),
          py::arg("max_phi0") = py::none(), py::arg("max_weight") = py::none());
}

}  // namespace windloads::python
