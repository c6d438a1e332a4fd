#include "monitor/http_routes.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace windloads::monitor {

std::string content_type_of(const std::string& name) {
    const auto ends_with = [&](const std::string& ext) {
        return name.size() >= ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0;
    };
    if (ends_with(".html")) return "text/html; charset=utf-8";
    if (ends_with(".js")) return "text/javascript; charset=utf-8";
    if (ends_with(".css")) return "text/css; charset=utf-8";
    if (ends_with(".svg")) return "image/svg+xml";
    return "application/octet-stream";
}

std::map<std::string, WebFile> load_web_files(const std::string& dir) {
    std::map<std::string, WebFile> files;
    for (const char* name : {"index.html", "monitor.js", "monitor.css", "favicon.svg"}) {
        const std::string path = dir + "/" + name;
        std::ifstream in(path, std::ios::binary);
        if (!in) throw std::runtime_error("cannot read the page's file " + path);
        std::stringstream ss;
        ss << in.rdbuf();
        files[name] = {content_type_of(name), ss.str()};
    }
    return files;
}

namespace {
Reply text(int status, const std::string& body) {
    Reply r;
    r.status = status;
    r.content_type = "text/plain; charset=utf-8";
    r.body = body;
    return r;
}
}  // namespace

Reply route(const std::string& method, const std::string& path, const Content& content) {
    if (method != "GET" && method != "HEAD") {
        Reply r = text(405, "method not allowed: the monitor only reads (GET, HEAD)\n");
        r.allow = "GET, HEAD";
        return r;
    }
    if (path.empty() || path.front() != '/') return text(400, "bad request: the path must start with '/'\n");
    if (path == "/stream") {
        Reply r;
        r.content_type = "text/event-stream";
        r.stream = true;
        return r;
    }
    if (path == "/api/layout" || path == "/api/state") {
        Reply r;
        r.content_type = "application/json";
        r.body = path == "/api/layout" ? content.layout() : content.state();
        return r;
    }
    const std::string name = path == "/" ? "index.html" : path.substr(path.empty() ? 0 : 1);
    if (content.files && name.find('/') == std::string::npos) {
        const auto it = content.files->find(name);
        if (it != content.files->end()) {
            Reply r;
            r.content_type = it->second.content_type;
            r.body = it->second.body;
            return r;
        }
    }
    return text(404, "not found: " + path + "\n");
}

}  // namespace windloads::monitor
