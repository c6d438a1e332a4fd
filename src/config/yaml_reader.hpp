// Strict reading of YAML into typed values: unknown or missing keys, wrong types and non-finite
// numbers are errors that name the file, the line and the key.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "windloads/config/config_error.hpp"

namespace windloads::config {

// Parses a whole document; a syntax error becomes a ConfigError with its line.
YAML::Node parse_yaml_file(const std::string& path);
YAML::Node parse_yaml_text(const std::string& text, const std::string& display_name);

// One mapping, read key by key; finish() rejects the keys nobody asked for.
class MapReader {
public:
    MapReader(const YAML::Node& node, std::string file, std::string path);

    YAML::Node required(const std::string& key);
    YAML::Node optional(const std::string& key);  // null node when absent
    bool has(const std::string& key) const;
    void finish() const;

    [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& problem) const;
    // "FILE:LINE: key" of a node, as fail() names it (for a warning).
    std::string where(const YAML::Node& at, const std::string& key) const;
    std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
    const std::string& file() const { return file_; }

    double number(const std::string& key);
    double positive(const std::string& key);  // a number > 0
    // One of the allowed words; fallback when the key is absent.
    std::string choice(const std::string& key, const std::vector<std::string>& allowed, const std::string& fallback);
    std::string text(const std::string& key);
    std::vector<double> numbers(const std::string& key);
    MapReader map(const std::string& key);

private:
    YAML::Node node_;
    std::string file_, path_;
    std::vector<std::string> taken_;
};

// Runs a loader; any yaml-cpp exception that escapes it becomes a ConfigError with its line.
template <typename F>
auto reading(const std::string& file, F&& load) -> decltype(load()) {
    try {
        return load();
    } catch (const YAML::Exception& e) {
        throw ConfigError(file + (e.mark.line >= 0 ? ":" + std::to_string(e.mark.line + 1) : std::string()) + ": " + e.msg);
    }
}

// Value converters; `where` is the reader whose key `key` holds the node.
double to_number(const YAML::Node& node, const MapReader& where, const std::string& key);
std::vector<double> to_numbers(const YAML::Node& node, const MapReader& where, const std::string& key);

}  // namespace windloads::config
