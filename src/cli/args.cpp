#include "cli/args.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "config/yaml_reader.hpp"

namespace windloads::cli {

Args::Args(int argc, char** argv, const char* usage, const std::vector<std::string>& value_options,
           const std::vector<std::string>& flags) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            std::cout << usage;
            std::exit(kExitOk);
        }
        if (std::find(flags.begin(), flags.end(), arg) != flags.end()) {
            values_[arg] = "1";
        } else if (std::find(value_options.begin(), value_options.end(), arg) != value_options.end()) {
            if (i + 1 >= argc) throw UsageError(arg + " needs a value");
            values_[arg] = argv[++i];
        } else {
            throw UsageError("unknown option '" + arg + "' (see --help)");
        }
    }
}

std::string Args::value(const std::string& option, const std::string& fallback) const {
    const auto it = values_.find(option);
    return it == values_.end() ? fallback : it->second;
}

std::string Args::required(const std::string& option) const {
    if (!has(option)) throw UsageError("missing " + option + " (see --help)");
    return value(option);
}

long Args::integer(const std::string& option, long fallback) const {
    if (!has(option)) return fallback;
    const std::string text = value(option);
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0') throw UsageError(option + ": expected a whole number, got '" + text + "'");
    return v;
}

double Args::number(const std::string& option, double fallback) const {
    if (!has(option)) return fallback;
    const std::string text = value(option);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) {
        throw UsageError(option + ": expected a number, got '" + text + "'");
    }
    return v;
}

int run_main(const char* name, const std::function<int()>& body) {
    try {
        return body();
    } catch (const UsageError& e) {
        std::fprintf(stderr, "%s: %s\n", name, e.what());
        return kExitBadInput;
    } catch (const config::ConfigError& e) {
        std::fprintf(stderr, "%s: %s\n", name, e.what());
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", name, e.what());
        return kExitFailure;
    }
}

}  // namespace windloads::cli
