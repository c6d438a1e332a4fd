// What the monitor answers to each request, as a pure function of the method and the path: the
// page's files, the layout and state as JSON, the stream; 404 for any other path, 405 for a
// method other than GET or HEAD, 400 for a path that does not start with '/'.  (A request that
// does not parse gets 400 from the HTTP library before it comes here.)
#pragma once

#include <functional>
#include <map>
#include <string>

namespace windloads::monitor {

struct WebFile {
    std::string content_type;
    std::string body;
};

// The page's files by name (index.html, monitor.js, monitor.css, favicon.svg), read from `dir`
// (data_directory()/monitor): each must be there (std::runtime_error naming the one that is not).
std::map<std::string, WebFile> load_web_files(const std::string& dir);
// By extension: text/html, text/javascript, text/css, image/svg+xml, else application/octet-stream.
std::string content_type_of(const std::string& name);

struct Reply {
    int status = 200;
    std::string content_type;
    std::string body;
    bool stream = false;  // /stream: the caller streams the frames (Server-Sent Events)
    std::string allow;    // 405: the Allow header
};

struct Content {
    const std::map<std::string, WebFile>* files = nullptr;
    std::function<std::string()> layout;  // the span's layout JSON
    std::function<std::string()> state;   // the current state JSON
};

// path: the request's path (decoded, without the query: the query is ignored).
Reply route(const std::string& method, const std::string& path, const Content& content);

}  // namespace windloads::monitor
