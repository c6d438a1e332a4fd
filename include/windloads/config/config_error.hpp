// The one error every config reader throws: what() reads "FILE:LINE: KEY: problem", so that a
// message names what is wrong and where, whichever executable or binding shows it.
#pragma once

#include <stdexcept>

namespace windloads::config {

class ConfigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace windloads::config
