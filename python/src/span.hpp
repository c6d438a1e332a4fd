// The Span class of the module (span configs, config/spans/*.yaml), shared with the files that
// take a span as an argument.
#pragma once

#include <memory>

#include "common.hpp"
#include "config/span.hpp"

namespace windloads::python {

struct Span {
    config::SpanConfig config;
};

// A Span object, or a name or path loaded as one.
std::shared_ptr<Span> span_argument(const py::handle& value);

}  // namespace windloads::python
