// --listen HOST:PORT of windloads-monitor: parsed and checked before anything binds.
#pragma once

#include <stdexcept>
#include <string>

namespace windloads::monitor {

struct ListenAddress {
    std::string host;   // an IPv4 address, an IPv6 address (without brackets) or "localhost"
    int port = 0;       // 0: any free port (the monitor prints the one it got)
    bool ipv6 = false;
    bool loopback = false;  // 127.0.0.0/8, ::1, localhost
    // http://HOST:PORT/ with the port given (brackets around an IPv6 address).
    std::string url(int actual_port) const;
};

struct BadListenAddress : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

// "127.0.0.1:8080", "0.0.0.0:8080", "localhost:0", "[::1]:8080"; anything else (a host name, a
// missing or non-numeric port, a port above 65535, an address that does not parse) throws
// BadListenAddress with a message that says what was expected.
ListenAddress parse_listen_address(const std::string& text);

}  // namespace windloads::monitor
