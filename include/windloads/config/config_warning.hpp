// Warnings of the config readers: a config that loads, but that is likely to give nonsense (an
// ill-conditioned indicial function).  Errors stay ConfigError ("FILE:LINE: key: problem");
// a warning reads the same way and is given once per load to the handler, by default printed on
// standard error as "windloads: warning: FILE:LINE: key: problem".
#pragma once

#include <functional>
#include <string>

namespace windloads::config {

using WarningHandler = std::function<void(const std::string& message)>;

// Where warnings go from now on (nullptr: back to standard error); returns the previous handler
// (nullptr when it was the default).  Thread-safe; the handler is called on the loading thread.
WarningHandler set_warning_handler(WarningHandler handler);

// Gives the message to the handler.
void warn(const std::string& message);

}  // namespace windloads::config
