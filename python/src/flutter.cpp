// windloads.flutter's C++ half: structure::flutter_speed of a section oscillator (deck +
// structure) or of a span's modes (span + structure), as windloads-flutter sets them up, and
// structure::aeroelastic_branches for windloads.aeroelastic_modes.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "config/structure.hpp"
#include "deck.hpp"
#include "span.hpp"
#include "structure/flutter.hpp"
#include "windloads/config/deck_loader.hpp"

namespace windloads::python {

namespace {

structure::AeroelasticSpan system_of(const py::handle& structure_value, const py::handle& deck_value, const py::handle& span_value,
                                     const std::optional<double>& air_density) {
    const auto structure = config::load_structure(structure_value.cast<std::filesystem::path>().string());
    if (deck_value.is_none() == span_value.is_none()) throw py::value_error("give deck= (a section oscillator) or span= (a span's modes)");
    structure::AeroelasticSpan system;
    if (!span_value.is_none()) {
        const auto span = span_argument(span_value);
        system = config::aeroelastic_span(structure, span->config);
        if (air_density) system.air_density = *air_density;
    } else {
        if (structure.modal()) {
            throw py::value_error("structure: " + structure.file + " is a modal structure: it needs span= (its sections' positions and decks)");
        }
        aero::DeckAerodynamics deck = py::isinstance<Deck>(deck_value)
                                          ? deck_value.cast<std::shared_ptr<Deck>>()->aero
                                          : config::load_deck(deck_value.cast<std::filesystem::path>().string());
        system = structure::section_span(*structure.section, deck, air_density ? *air_density : 1.225);
    }
    if (!(system.air_density > 0.0)) throw py::value_error("air_density: expected > 0");
    return system;
}

py::dict flutter(const py::handle& structure_value, const py::handle& deck_value, const py::handle& span_value,
                 const std::optional<double>& air_density, double speed_min, double speed_max, int grid) {
    const auto system = system_of(structure_value, deck_value, span_value, air_density);
    if (!(speed_min > 0.0 && speed_max > speed_min && std::isfinite(speed_max))) {
        throw py::value_error("speed_min, speed_max: need 0 < speed_min < speed_max");
    }
    if (grid < 2) throw py::value_error("grid: expected at least 2 speeds");
    structure::FlutterPoint f;
    {
        py::gil_scoped_release release;
        f = structure::flutter_speed(system, speed_min, speed_max, grid);
    }
    auto name = [&](int mode) { return py::str(system.structure.modes[static_cast<std::size_t>(mode)].name); };
    py::dict out;
    out["found"] = f.found;
    out["kind"] = f.found ? py::object(py::str(structure::instability_name(f.kind))) : py::object(py::none());
    out["speed"] = f.found ? f.speed : std::nan("");
    out["frequency"] = f.found ? f.frequency : std::nan("");
    out["mode"] = f.found ? py::object(py::int_(f.mode)) : py::object(py::none());
    out["mode_name"] = f.found ? py::object(name(f.mode)) : py::object(py::none());
    // K = omega B / U of the first section's deck, as windloads-flutter prints it.
    out["reduced_frequency"] = f.found ? system.decks.front().width * 2.0 * 3.14159265358979323846 * f.frequency / f.speed : std::nan("");
    const bool diverges = f.divergence_mode >= 0;
    out["divergence_speed"] = diverges ? f.divergence_speed : std::nan("");
    out["divergence_mode"] = diverges ? py::object(py::int_(f.divergence_mode)) : py::object(py::none());
    py::list unconverged;
    for (const auto& p : f.unconverged) unconverged.append(py::make_tuple(p.speed, p.mode));
    out["unconverged"] = unconverged;
    return out;
}

py::dict modes(const py::handle& structure_value, const py::handle& deck_value, const py::handle& span_value,
               const std::optional<double>& air_density, const py::handle& speeds_value) {
    const auto system = system_of(structure_value, deck_value, span_value, air_density);
    const auto speeds = vector_argument(speeds_value, "speeds");
    require_finite(speeds, "speeds", "wind speeds must be finite and > 0");
    for (py::ssize_t i = 0; i < speeds.shape(0); ++i) {
        if (!(speeds.at(i) > 0.0)) throw py::value_error("speeds[" + std::to_string(i) + "]: wind speeds must be > 0 [m/s]");
    }
    const py::ssize_t n = speeds.shape(0), k = static_cast<py::ssize_t>(system.structure.modes.size());
    py::array_t<double> frequency({n, k}), damping({n, k});
    py::array_t<bool> converged({n, k});
    std::fill(frequency.mutable_data(), frequency.mutable_data() + n * k, std::nan(""));
    std::fill(damping.mutable_data(), damping.mutable_data() + n * k, std::nan(""));
    std::fill(converged.mutable_data(), converged.mutable_data() + n * k, false);
    {
        // One walk up the distinct speeds in increasing order (the branches are followed from
        // U -> 0), each result put back where its speed was asked for.
        py::gil_scoped_release release;
        std::vector<double> sorted(speeds.data(), speeds.data() + n);
        std::sort(sorted.begin(), sorted.end());
        sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
        const auto walk = structure::aeroelastic_branches(system, sorted);
        for (py::ssize_t i = 0; i < n; ++i) {
            const auto at = std::lower_bound(sorted.begin(), sorted.end(), speeds.data()[i]) - sorted.begin();
            const auto& ms = walk[static_cast<std::size_t>(at)];
            for (py::ssize_t j = 0; j < k && j < static_cast<py::ssize_t>(ms.size()); ++j) {
                frequency.mutable_at(i, j) = ms[static_cast<std::size_t>(j)].frequency;
                damping.mutable_at(i, j) = ms[static_cast<std::size_t>(j)].damping;
                converged.mutable_at(i, j) = ms[static_cast<std::size_t>(j)].converged;
            }
        }
    }
    py::list names;
    for (const auto& mode : system.structure.modes) names.append(mode.name);
    py::dict out;
    out["frequency"] = frequency;
    out["damping"] = damping;
    out["converged"] = converged;
    out["mode_names"] = names;
    return out;
}

}  // namespace

void init_flutter(py::module_& m) {
    m.def("_flutter", &flutter, py::arg("structure"), py::arg("deck") = py::none(), py::arg("span") = py::none(),
          py::arg("air_density") = py::none(), py::arg("speed_min") = 5.0, py::arg("speed_max") = 300.0, py::arg("grid") = 200);
    m.def("_aeroelastic_modes", &modes, py::arg("structure"), py::arg("deck") = py::none(), py::arg("span") = py::none(),
          py::arg("air_density") = py::none(), py::arg("speeds") = py::none());
}

}  // namespace windloads::python
