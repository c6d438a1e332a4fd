// C++ exceptions -> Python exceptions with the same message:
//   config::ConfigError      -> windloads.ConfigError (a ValueError): "FILE:LINE: key: problem",
//                               or "no deck named 'x' (looked in: ...)"
//   windloads::ClientTimeout -> windloads.ClientTimeout (a TimeoutError) with .silent_sections
//   std::invalid_argument    -> ValueError (pybind11's own translation), other runtime errors
//                               -> RuntimeError
// and config warnings (config::warn) -> warnings.warn(message, windloads.ConfigWarning).
// The Python classes live in windloads/_errors.py so that they can be documented and caught
// without the C++ module.
#include "common.hpp"

#include <pybind11/stl.h>

#include "aero/state_codec.hpp"
#include "windloads/client.hpp"
#include "windloads/config/config_error.hpp"
#include "windloads/config/config_warning.hpp"

namespace windloads::python {

namespace {
void raise(const char* class_name, const py::tuple& args) {
    const py::object cls = py::module_::import("windloads._errors").attr(class_name);
    const py::object error = cls(*args);
    PyErr_SetObject(cls.ptr(), error.ptr());
}
}  // namespace

void init_errors(py::module_&) {
    // Config warnings (an ill-conditioned deck) through Python's warnings module, as
    // windloads.ConfigWarning; a filter that makes them errors raises from the load.
    config::set_warning_handler([](const std::string& message) {
        py::gil_scoped_acquire gil;
        const py::object cls = py::module_::import("windloads._errors").attr("ConfigWarning");
        if (PyErr_WarnEx(cls.ptr(), message.c_str(), 1) < 0) throw py::error_already_set();
    });
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const ClientTimeout& e) {
            raise("ClientTimeout", py::make_tuple(e.what(), py::cast(e.silent_sections())));
        } catch (const config::ConfigError& e) {
            raise("ConfigError", py::make_tuple(e.what()));
        } catch (const aero::CheckpointError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
    });
}

}  // namespace windloads::python
