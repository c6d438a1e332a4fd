#include "windloads/config/config_warning.hpp"

#include <cstdio>
#include <mutex>

namespace windloads::config {

namespace {
std::mutex& handler_mutex() {
    static std::mutex m;
    return m;
}
WarningHandler& current_handler() {
    static WarningHandler h;
    return h;
}
}  // namespace

WarningHandler set_warning_handler(WarningHandler handler) {
    std::lock_guard<std::mutex> lock(handler_mutex());
    WarningHandler previous = std::move(current_handler());
    current_handler() = std::move(handler);
    return previous;
}

void warn(const std::string& message) {
    WarningHandler h;
    {
        std::lock_guard<std::mutex> lock(handler_mutex());
        h = current_handler();
    }
    if (h) {
        h(message);
    } else {
        std::fprintf(stderr, "windloads: warning: %s\n", message.c_str());
        std::fflush(stderr);
    }
}

}  // namespace windloads::config
