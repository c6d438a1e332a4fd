#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "config/wind.hpp"

using namespace windloads;
namespace fs = std::filesystem;

namespace {
const std::string kGood =
    "name: w\n"                                                           // 1
    "spectrum: von_karman\n"                                              // 2
    "time_step: 0.05\n"                                                   // 3
    "seed: 3\n"                                                           // 4
    "u: {intensity: 0.1, length_scale: 100, coherence_decay: 10}\n"       // 5
    "w: {intensity: 0.05, length_scale: 8, coherence_decay: 6.5}\n";      // 6

std::string error_of(const std::string& text) {
    const auto path = fs::temp_directory_path() / ("windloads_wind_" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(path) << text;
    try {
        config::load_wind_file(path.string());
    } catch (const config::ConfigError& e) {
        return e.what();
    }
    return "";
}

std::string replaced(const std::string& from, const std::string& to) {
    std::string s = kGood;
    return s.replace(s.find(from), from.size(), to);
}
}  // namespace

TEST(WindConfig, ShippedConfigLoads) {
    const auto w = config::load_wind_file(WINDLOADS_CONFIG_DIR "/wind/open_terrain.yaml");
    EXPECT_EQ(w.field.model, wind::SpectrumModel::von_karman);
    EXPECT_DOUBLE_EQ(w.field.u.intensity, 0.10);
    EXPECT_DOUBLE_EQ(w.field.w.length_scale, 8.33);
    EXPECT_EQ(w.field.seed, 2024u);
    EXPECT_EQ(error_of(kGood), "");
}

TEST(WindConfig, ErrorsNameFileLineAndKey) {
    EXPECT_NE(error_of(replaced("spectrum: von_karman", "spectrum: dryden")).find(".yaml:2: spectrum: expected one of von_karman, kaimal"),
              std::string::npos);
    EXPECT_NE(error_of(replaced("time_step: 0.05", "time_step: 0")).find(".yaml:3: time_step: must be > 0"), std::string::npos);
    EXPECT_NE(error_of(replaced("seed: 3", "seed: -1")).find(".yaml:4: seed: expected a whole number"), std::string::npos);
    EXPECT_NE(error_of(replaced("length_scale: 100", "length_scale: -5")).find(".yaml:5: u.length_scale: must be > 0"),
              std::string::npos);
    EXPECT_NE(error_of(replaced("intensity: 0.05,", "intensity: 0.05, sigma: 2,")).find(".yaml:6: w: give exactly one"),
              std::string::npos)
        << error_of(replaced("intensity: 0.05,", "intensity: 0.05, sigma: 2,"));
    EXPECT_NE(error_of(kGood + "gusts: 3\n").find(".yaml:7: gusts: unknown key"), std::string::npos);
    EXPECT_NE(error_of(replaced("coherence_decay: 10", "coherence_decay: .nan")).find("u.coherence_decay: must be a finite number"),
              std::string::npos);
    EXPECT_NE(error_of(kGood + "lead_time: 500\n").find("lead_time: must be > 0 and at most 2048 time steps"), std::string::npos);
}
