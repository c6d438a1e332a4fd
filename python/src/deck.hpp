// The Deck and IndicialFunction classes of the module (other files take decks as arguments).
#pragma once

#include <complex>
#include <memory>

#include "common.hpp"
#include "windloads/aero/deck.hpp"

namespace windloads::python {

// A deck as Python holds it: the C++ struct, immutable once made.
struct Deck {
    aero::DeckAerodynamics aero;
};

// f(x) for each x: a float for a scalar, an array of x's shape otherwise.
template <typename F>
py::object map_real(const DoubleArray& x, F f) {
    if (x.ndim() == 0) return py::float_(f(*x.data()));
    py::array_t<double> out(std::vector<py::ssize_t>(x.shape(), x.shape() + x.ndim()));
    double* o = out.mutable_data();
    const double* in = x.data();
    for (py::ssize_t i = 0; i < x.size(); ++i) o[i] = f(in[i]);
    return std::move(out);
}

template <typename F>
py::object map_complex(const DoubleArray& x, F f) {
    if (x.ndim() == 0) return py::cast(f(*x.data()));
    py::array_t<std::complex<double>> out(std::vector<py::ssize_t>(x.shape(), x.shape() + x.ndim()));
    auto* o = out.mutable_data();
    const double* in = x.data();
    for (py::ssize_t i = 0; i < x.size(); ++i) o[i] = f(in[i]);
    return std::move(out);
}

}  // namespace windloads::python
