// Shared helpers of the unit tests.
#pragma once

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

#include "windloads/aero/section_model.hpp"
#include "windloads/config/deck_loader.hpp"

namespace windloads::test_support {

// A real file with the text, in a folder of this test process (windloads_<tag>_<pid>).
inline std::filesystem::path write_temp_file(const std::string& tag, const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / ("windloads_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / name) << text;
    return dir / name;
}

inline std::string read_file(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline aero::DeckAerodynamics shipped_deck(const std::string& name) {
    return config::load_deck_file(std::string(WINDLOADS_CONFIG_DIR) + "/decks/" + name + ".yaml");
}

template <typename T>
bool same_bits(const T& a, const T& b) {
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Bit-for-bit equality of two section states, every member.
inline bool same_bits(const aero::SectionState& a, const aero::SectionState& b) {
    return a.started == b.started && a.steps == b.steps && same_bits(a.time, b.time) && same_bits(a.memory, b.memory) &&
           same_bits(a.last_step, b.last_step) && same_bits(a.weights_step, b.weights_step) &&
           same_bits(a.weights_previous_step, b.weights_previous_step) &&
           a.linear_steps_left == b.linear_steps_left && same_bits(a.weights, b.weights) &&
           a.history.newest == b.history.newest && a.history.stored == b.history.stored &&
           a.history.sums.size() == b.history.sums.size() &&
           (a.history.sums.empty() ||
            std::memcmp(a.history.sums.data(), b.history.sums.data(), a.history.sums.size() * sizeof(double)) == 0) &&
           a.history.samples.size() == b.history.samples.size() &&
           (a.history.samples.empty() ||
            std::memcmp(a.history.samples.data(), b.history.samples.data(), a.history.samples.size() * sizeof(double)) == 0);
}

inline bool same_bits(const aero::SectionLoads& a, const aero::SectionLoads& b) {
    return std::memcmp(&a, &b, sizeof(aero::SectionLoads)) == 0;
}

}  // namespace windloads::test_support
