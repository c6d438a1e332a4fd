// Command-line handling shared by every executable: options, exit codes, errors at the edge.
#pragma once

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace windloads::cli {

// Exit codes of every executable.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;       // a DDS or I/O failure
constexpr int kExitBadInput = 2;      // bad option or config: the message names file, line and key
constexpr int kExitPeerTimeout = 3;   // a peer did not answer in time: the message names it
constexpr int kExitIncomplete = 4;    // the recorder missed steps

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// --name value options and --flag switches; --help prints the usage and exits 0.  An option
// given twice keeps both values: value() is the last, all() every one (repeatable options).
class Args {
public:
    Args(int argc, char** argv, const char* usage, const std::vector<std::string>& value_options,
         const std::vector<std::string>& flags);
    bool has(const std::string& option) const { return values_.count(option) != 0; }
    std::string value(const std::string& option, const std::string& fallback = "") const;
    std::vector<std::string> all(const std::string& option) const;
    std::string required(const std::string& option) const;
    long integer(const std::string& option, long fallback) const;
    double number(const std::string& option, double fallback) const;
    double positive(const std::string& option, double fallback) const;
    // One of `choices` (the fallback when absent).
    std::string choice(const std::string& option, const std::vector<std::string>& choices, const std::string& fallback) const;
    // A comma-separated list (the fallback when absent), each item one of `choices`, or any item
    // when `choices` is empty; an empty list is an error.
    std::vector<std::string> list(const std::string& option, const std::vector<std::string>& fallback,
                                  const std::vector<std::string>& choices = {}) const;
    // A comma-separated list of finite numbers, or of numbers > 0 (the fallback when absent).
    std::vector<double> numbers(const std::string& option, const std::vector<double>& fallback) const;
    std::vector<double> positives(const std::string& option, const std::vector<double>& fallback) const;

private:
    std::map<std::string, std::vector<std::string>> values_;
};

// Runs one of the shipped plot scripts (data_directory()/plots/SCRIPT) with Debian's
// /usr/bin/python3 (numpy, matplotlib) and the arguments; throws std::runtime_error if it fails.
void run_plot_script(const std::string& script, const std::vector<std::string>& arguments);

// Runs an executable's body and turns errors into a one-line message and an exit code.
int run_main(const char* name, const std::function<int()>& body);

}  // namespace windloads::cli
