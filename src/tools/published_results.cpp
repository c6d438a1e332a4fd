#include "tools/published_results.hpp"

#include <cmath>

namespace windloads::tools {

namespace {
struct Row {
    const char* deck;
    const char* input;
    const char* output;
    double k;
    PublishedResult values;
};

// Thesis VII.b (Akashi) and VII.c (Tsurumi), as printed.
const Row kRows[] = {
    {"akashi", "alpha", "lift", 0.2, {1.94, -2.74, 1.97, -2.75}},
    {"akashi", "alpha", "moment", 0.2, {0.298, 0.095, 0.265, -0.07}},
    {"akashi", "alpha", "lift", 0.5, {2.84, -2.54, 2.85, -2.56}},
    {"akashi", "alpha", "moment", 0.5, {0.29, -0.27, 0.27, -0.15}},
    {"akashi", "alpha", "lift", 1.0, {4.13, -2.59, 4.12, -2.60}},
    {"akashi", "alpha", "moment", 1.0, {0.28, -0.27, 0.27, -0.28}},
    {"akashi", "heave", "lift", 0.2, {0.095, -2.73, 0.123, -2.88}},
    {"akashi", "heave", "moment", 0.2, {0.017, 0.0, 0.017, 0.0}},
    {"akashi", "heave", "lift", 0.5, {0.11, -2.62, 0.138, -2.73}},
    {"akashi", "heave", "moment", 0.5, {0.017, 0.0, 0.017, -0.01}},
    {"akashi", "heave", "lift", 1.0, {0.15, -2.35, 0.17, -2.51}},
    {"akashi", "heave", "moment", 1.0, {0.017, 0.0, 0.017, -0.01}},
    {"tsurumi", "alpha", "lift", 0.2, {4.04, -3.08, 4.12, -3.07}},
    {"tsurumi", "alpha", "moment", 0.2, {0.89, -0.13, 0.89, -0.13}},
    {"tsurumi", "alpha", "lift", 0.5, {3.68, -3.03, 3.74, -3.04}},
    {"tsurumi", "alpha", "moment", 0.5, {0.78, -0.18, 0.78, -0.19}},
    {"tsurumi", "alpha", "lift", 1.0, {4.07, -2.78, 4.05, -2.76}},
    {"tsurumi", "alpha", "moment", 1.0, {0.70, -0.15, 0.70, -0.14}},
    {"tsurumi", "heave", "lift", 0.2, {0.18, 2.69, 0.18, 2.69}},
    {"tsurumi", "heave", "moment", 0.2, {0.043, -0.42, 0.043, -0.42}},
    {"tsurumi", "heave", "lift", 0.5, {0.21, 2.12, 0.21, 2.11}},
    {"tsurumi", "heave", "moment", 0.5, {0.029, -0.72, 0.029, -0.73}},
    {"tsurumi", "heave", "lift", 1.0, {0.26, 1.50, 0.26, 1.43}},
    {"tsurumi", "heave", "moment", 1.0, {0.018, -0.78, 0.018, -0.78}},
};
}  // namespace

std::optional<PublishedResult> published_result(const std::string& deck, const std::string& input,
                                                const std::string& output, double k) {
    for (const auto& r : kRows) {
        if (deck == r.deck && input == r.input && output == r.output && std::abs(k - r.k) < 1e-9) return r.values;
    }
    return std::nullopt;
}

}  // namespace windloads::tools
