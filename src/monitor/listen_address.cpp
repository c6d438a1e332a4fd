#include "monitor/listen_address.hpp"

#include <arpa/inet.h>

#include <cctype>

namespace windloads::monitor {

namespace {
[[noreturn]] void bad(const std::string& text, const std::string& why) {
    throw BadListenAddress("--listen '" + text + "': " + why +
                           " (expected HOST:PORT, HOST an IPv4 address, [IPv6] or localhost, PORT 0..65535)");
}
}  // namespace

std::string ListenAddress::url(int actual_port) const {
    return "http://" + (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(actual_port) + "/";
}

ListenAddress parse_listen_address(const std::string& text) {
    ListenAddress a;
    std::string port;
    if (!text.empty() && text.front() == '[') {
        const auto close = text.find(']');
        if (close == std::string::npos) bad(text, "no ']' after the IPv6 address");
        a.host = text.substr(1, close - 1);
        if (close + 1 >= text.size() || text[close + 1] != ':') bad(text, "no ':PORT' after the address");
        port = text.substr(close + 2);
        in6_addr addr{};
        if (inet_pton(AF_INET6, a.host.c_str(), &addr) != 1) bad(text, "'" + a.host + "' is not an IPv6 address");
        a.ipv6 = true;
        a.loopback = IN6_IS_ADDR_LOOPBACK(&addr);
    } else {
        const auto colon = text.rfind(':');
        if (colon == std::string::npos) bad(text, "no ':PORT'");
        a.host = text.substr(0, colon);
        port = text.substr(colon + 1);
        if (a.host == "localhost") {
            a.loopback = true;
        } else {
            in_addr addr{};
            if (inet_pton(AF_INET, a.host.c_str(), &addr) != 1) bad(text, "'" + a.host + "' is not an IPv4 address");
            a.loopback = (ntohl(addr.s_addr) >> 24) == 127;
        }
    }
    if (port.empty() || port.size() > 5) bad(text, "the port is not a number 0..65535");
    for (const char c : port) {
        if (!std::isdigit(static_cast<unsigned char>(c))) bad(text, "the port is not a number 0..65535");
    }
    const long p = std::stol(port);
    if (p > 65535) bad(text, "the port is not a number 0..65535");
    a.port = static_cast<int>(p);
    return a;
}

}  // namespace windloads::monitor
