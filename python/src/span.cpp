// windloads.Span over config::SpanConfig (config::load_span: a name or a path).
#include "span.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

#include "deck.hpp"

namespace windloads::python {

std::shared_ptr<Span> span_argument(const py::handle& value) {
    if (py::isinstance<Span>(value)) return value.cast<std::shared_ptr<Span>>();
    if (py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__")) {
        return std::make_shared<Span>(Span{config::load_span(value.cast<std::filesystem::path>().string())});
    }
    throw py::value_error("span: expected a windloads.Span, a span name or a path");
}

namespace {

struct Section {
    config::SectionConfig config;
};

const char* kSpanDoc = R"doc(
A span experiment (config/spans/*.yaml): its sections and the settings they share, as the
section nodes, the gust node and windloads-solver read it.

    span = windloads.Span.load("akashi_8")          # a shipped name, or a path
    for s in span.sections: print(s.id, s.y, s.mean_wind_speed)
    model = windloads.SectionModel.from_span(span, 1)

Attributes: name, file, domain_id, air_density [kg/m^3], time_step [s], steps, gust_from_dds,
wind_file (None without one), gust_timeout [s] (None: wait), topics (dict), sections (list of
SpanSection, in the span's order).  Errors: windloads.ConfigError (FILE:LINE: key: problem).
)doc";

}  // namespace

void init_span(py::module_& m) {
    py::class_<Section>(m, "SpanSection",
                        "One section of a span: id, y [m] (spanwise), deck (windloads.Deck), deck_file,\n"
                        "influence_length [m], mean_wind_speed U [m/s], static_angle alpha_s [rad].")
        .def_property_readonly("id", [](const Section& s) { return s.config.id; }, "Section id.")
        .def_property_readonly("y", [](const Section& s) { return s.config.y; }, "Spanwise position [m].")
        .def_property_readonly("deck", [](const Section& s) { return std::make_shared<Deck>(Deck{s.config.deck}); }, "The deck.")
        .def_property_readonly("deck_file", [](const Section& s) { return s.config.deck_file; }, "The deck's file.")
        .def_property_readonly("influence_length", [](const Section& s) { return s.config.influence_length; },
                               "Spanwise length the section stands for [m] (nodal load = load per span x this).")
        .def_property_readonly("mean_wind_speed", [](const Section& s) { return s.config.mean_wind_speed; }, "U [m/s].")
        .def_property_readonly("static_angle", [](const Section& s) { return s.config.static_angle; }, "alpha_s [rad].")
        .def("__repr__", [](const Section& s) {
            return "SpanSection(id=" + std::to_string(s.config.id) + ", y=" + std::string(py::repr(py::float_(s.config.y))) +
                   ", deck='" + s.config.deck.name + "')";
        });

    py::class_<Span, std::shared_ptr<Span>>(m, "Span", kSpanDoc)
        .def_static("load", [](const py::handle& v) { return span_argument(v); }, py::arg("name_or_path"),
                    "Span.load(name_or_path): a span by name ('akashi_8') or path; decks and the wind config it names\n"
                    "are found as the nodes find them.  Raises windloads.ConfigError.")
        .def_property_readonly("name", [](const Span& s) { return s.config.name; }, "The span's name.")
        .def_property_readonly("file", [](const Span& s) { return s.config.file; }, "The file it was read from.")
        .def_property_readonly("domain_id", [](const Span& s) { return s.config.domain_id; }, "DDS domain id of its nodes.")
        .def_property_readonly("air_density", [](const Span& s) { return s.config.air_density; }, "rho [kg/m^3].")
        .def_property_readonly("time_step", [](const Span& s) { return s.config.time_step; }, "Motion time step [s].")
        .def_property_readonly("steps", [](const Span& s) { return s.config.steps; }, "Steps of a run.")
        .def_property_readonly("gust_from_dds", [](const Span& s) { return s.config.gust_from_dds; },
                               "True when the sections take their gust from the gust node (gust: {source: dds}).")
        .def_property_readonly("wind_file", [](const Span& s) -> py::object {
                if (s.config.wind_file.empty()) return py::none();
                return py::str(s.config.wind_file);
            }, "The wind config the gust node synthesises (gust.wind), or None.")
        .def_property_readonly("gust_timeout", [](const Span& s) { return s.config.gust_timeout; },
                               "How long a section waits for its gust [s]; None: as long as it takes.")
        .def_property_readonly("topics", [](const Span& s) {
                py::dict t;
                t["motion"] = s.config.topics.motion;
                t["gust"] = s.config.topics.gust;
                t["load"] = s.config.topics.load;
                t["heartbeat"] = s.config.topics.heartbeat;
                t["timing"] = s.config.topics.timing;
                return t;
            }, "The DDS topic names (motion, gust, load, heartbeat, timing).")
        .def_property_readonly("sections", [](const Span& s) {
                py::list out;
                for (const auto& c : s.config.sections) out.append(Section{c});
                return out;
            }, "The sections (SpanSection), in the span's order.")
        .def("__repr__", [](const Span& s) {
            return "Span('" + s.config.name + "', " + std::to_string(s.config.sections.size()) + " sections)";
        });
}

}  // namespace windloads::python
