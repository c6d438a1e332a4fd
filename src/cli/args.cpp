#include "cli/args.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "config/yaml_reader.hpp"
#include "windloads/config/search_path.hpp"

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
            values_[arg].push_back("1");
        } else if (std::find(value_options.begin(), value_options.end(), arg) != value_options.end()) {
            if (i + 1 >= argc) throw UsageError(arg + " needs a value");
            values_[arg].push_back(argv[++i]);
        } else {
            throw UsageError("unknown option '" + arg + "' (see --help)");
        }
    }
}

std::string Args::value(const std::string& option, const std::string& fallback) const {
    const auto it = values_.find(option);
    return it == values_.end() ? fallback : it->second.back();
}

std::vector<std::string> Args::all(const std::string& option) const {
    const auto it = values_.find(option);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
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

double Args::positive(const std::string& option, double fallback) const {
    const double v = number(option, fallback);
    if (!(v > 0.0)) throw UsageError(option + ": expected a number > 0, got '" + value(option) + "'");
    return v;
}

namespace {
std::string joined(const std::vector<std::string>& items, const char* separator) {
    std::string out;
    for (const auto& item : items) out += (out.empty() ? "" : separator) + item;
    return out;
}
}  // namespace

std::string Args::choice(const std::string& option, const std::vector<std::string>& choices, const std::string& fallback) const {
    if (!has(option)) return fallback;
    const std::string v = value(option);
    if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
        throw UsageError(option + ": expected " + joined(choices, " or ") + ", got '" + v + "'");
    }
    return v;
}

std::vector<std::string> Args::list(const std::string& option, const std::vector<std::string>& fallback,
                                    const std::vector<std::string>& choices) const {
    if (!has(option)) return fallback;
    std::vector<std::string> items;
    std::stringstream ss(value(option));
    for (std::string item; std::getline(ss, item, ',');) {
        if (item.empty()) continue;
        if (!choices.empty() && std::find(choices.begin(), choices.end(), item) == choices.end()) {
            throw UsageError(option + ": expected " + joined(choices, ", ") + ", got '" + item + "'");
        }
        items.push_back(item);
    }
    if (items.empty()) throw UsageError(option + ": an empty list");
    return items;
}

namespace {
// One item of a number list: finite, and > 0 when `positive`.
double list_number(const std::string& option, const std::string& item, bool positive) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0' || !std::isfinite(x) || (positive && !(x > 0.0))) {
        throw UsageError(option + ": expected numbers" + (positive ? " > 0" : "") + ", got '" + item + "'");
    }
    return x;
}
}  // namespace

std::vector<double> Args::numbers(const std::string& option, const std::vector<double>& fallback) const {
    if (!has(option)) return fallback;
    std::vector<double> v;
    for (const auto& item : list(option, {})) v.push_back(list_number(option, item, false));
    return v;
}

std::vector<double> Args::positives(const std::string& option, const std::vector<double>& fallback) const {
    if (!has(option)) return fallback;
    std::vector<double> v;
    for (const auto& item : list(option, {})) v.push_back(list_number(option, item, true));
    return v;
}

namespace {
// One shell word, quoted for /bin/sh.
std::string quoted(const std::string& word) {
    std::string q = "'";
    for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}
}  // namespace

void run_plot_script(const std::string& script, const std::vector<std::string>& arguments) {
    const auto path = config::data_directory() / "plots" / script;
    if (!std::filesystem::is_regular_file(path)) {
        throw std::runtime_error(path.string() + ": no such plot script (is WINDLOADS_DATA_DIR right?)");
    }
    std::string command = "/usr/bin/python3 " + quoted(path.string());
    for (const auto& a : arguments) command += " " + quoted(a);
    std::fflush(nullptr);  // our lines before the script's
    if (std::system(command.c_str()) != 0) throw std::runtime_error("the plot script failed: " + command);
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
