// windloads-fit as a user runs it: files in, a deck fragment and plots out, errors naming row and column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "windloads/config/deck_loader.hpp"
#include "process.hpp"

namespace fs = std::filesystem;
using namespace windloads;
using test_support::Process;

namespace {
const std::string kFit = std::string(WINDLOADS_BIN_DIR) + "/windloads-fit";

struct Dir {
    fs::path path = fs::temp_directory_path() / ("windloads_fit_" + std::to_string(::getpid()));
    Dir() { fs::create_directories(path); }
    ~Dir() { fs::remove_all(path); }
    std::string operator/(const std::string& name) const { return (path / name).string(); }
};

int run(const std::vector<std::string>& argv, const std::string& log) {
    Process p(argv, log);
    const auto st = p.wait(120);
    return st && WIFEXITED(*st) ? WEXITSTATUS(*st) : -1;
}
}  // namespace

TEST(FitTool, FragmentFromDerivativesIsADeckWithTheSameResponses) {
    Dir d;
    ASSERT_EQ(run({kFit, "--derivatives-of", "tsurumi", "--out", d / "fd.csv"}, d / "of.log"), 0) << test_support::read_text(d / "of.log");
    ASSERT_EQ(run({kFit, "--derivatives", d / "fd.csv", "--width", "38", "--lift-slope", "-3.370", "--moment-slope", "0.943",
                   "--out", d / "fit.yaml", "--plots", d / "plots"},
                  d / "fit.log"),
              0)
        << test_support::read_text(d / "fit.log");
    const std::string report = test_support::read_text(d / "fit.log");
    for (const char* name : {"H1", "H4", "A2", "A3"}) EXPECT_NE(report.find(name), std::string::npos) << report;
    // "Ready for config/decks/": with static coefficients added it loads as a deck.
    const std::string text = test_support::read_text(d / "fit.yaml") +
                             "static_coefficients:\n  valid_range_deg: [-6, 6]\n  polynomial: {drag: [0.1], lift: [0, -3.37], moment: [0, 0.943]}\n";
    const auto fitted = config::load_deck_text(text, "fit.yaml");
    const auto truth = config::load_deck_file(WINDLOADS_CONFIG_DIR "/decks/tsurumi.yaml");
    for (double k = 0.05; k <= 2.0; k *= 1.1) {
        EXPECT_NEAR(std::abs(fitted.lift_alpha.frequency_response(k) - truth.lift_alpha.frequency_response(k)), 0.0, 1e-6);
        EXPECT_NEAR(std::abs(fitted.moment_heave.frequency_response(k) - truth.moment_heave.frequency_response(k)), 0.0, 1e-6);
    }
    EXPECT_TRUE(fs::exists(d / "plots/fit_derivatives.png"));
    EXPECT_TRUE(fs::exists(d / "plots/indicial_functions.png"));
}

TEST(FitTool, BadInputNamesRowAndColumn) {
    Dir d;
    const std::string header = "# sign convention: Scanlan\nK,H1,H2,H3,H4,A1,A2,A3,A4\n";
    std::ofstream(d / "nan.csv") << header << "0.2,1,2,3,4,5,6,7,8\n0.4,1,2,3,4,5,6,7,8\n0.6,1,2,nan,4,5,6,7,8\n";
    EXPECT_EQ(run({kFit, "--derivatives", d / "nan.csv", "--width", "30", "--lift-slope", "-2", "--moment-slope", "0.5"},
                  d / "nan.log"),
              2);
    EXPECT_NE(test_support::read_text(d / "nan.log").find("nan.csv:5: column H3: 'nan' is not a finite number"), std::string::npos)
        << test_support::read_text(d / "nan.log");

    std::ofstream(d / "nosign.csv") << "K,H1,H2,H3,H4,A1,A2,A3,A4\n0.2,1,2,3,4,5,6,7,8\n";
    EXPECT_EQ(run({kFit, "--derivatives", d / "nosign.csv", "--width", "30", "--lift-slope", "-2", "--moment-slope", "0.5"},
                  d / "nosign.log"),
              2);
    EXPECT_NE(test_support::read_text(d / "nosign.log").find("nosign.csv:1: state the sign convention"), std::string::npos);

    std::ofstream(d / "header.csv") << "# sign convention: Scanlan\nK,H1,H2,H3,H5,A1,A2,A3,A4\n";
    EXPECT_EQ(run({kFit, "--derivatives", d / "header.csv", "--width", "30", "--lift-slope", "-2", "--moment-slope", "0.5"},
                  d / "header.log"),
              2);
    EXPECT_NE(test_support::read_text(d / "header.log").find("header.csv:2: column 5: unknown column 'H5'"), std::string::npos)
        << test_support::read_text(d / "header.log");

    std::ofstream(d / "few.csv") << header << "0.2,1,2,3,4,5,6,7,8\n0.4,1,2,3,4,5,6,7,8\n0.6,1,2,3,4,5,6,7,8\n";
    EXPECT_EQ(run({kFit, "--derivatives", d / "few.csv", "--width", "30", "--lift-slope", "-2", "--moment-slope", "0.5",
                   "--terms", "4"},
                  d / "few.log"),
              2);
    EXPECT_NE(test_support::read_text(d / "few.log").find("3 frequencies cannot determine 4 terms"), std::string::npos)
        << test_support::read_text(d / "few.log");
}

// A generated file names the deck, not the folders of the machine that wrote it: a config made
// here and shipped must not carry this checkout's path.
TEST(FitTool, GeneratedDerivativesCarryNoAbsolutePath) {
    Dir d;
    const std::string deck = WINDLOADS_CONFIG_DIR "/decks/tsurumi.yaml";
    ASSERT_EQ(run({kFit, "--derivatives-of", deck, "--out", d / "fd.csv"}, d / "of.log"), 0) << test_support::read_text(d / "of.log");
    const std::string text = test_support::read_text(d / "fd.csv");
    EXPECT_EQ(text.find(WINDLOADS_CONFIG_DIR), std::string::npos) << text.substr(0, 200);
    EXPECT_EQ(text.find('/'), std::string::npos) << text.substr(0, 200);
    EXPECT_NE(text.find("(deck tsurumi.yaml)"), std::string::npos) << text.substr(0, 200);
    // The shipped example was made the same way.
    const std::string shipped = test_support::read_text(WINDLOADS_CONFIG_DIR "/flutter/akashi_equivalent.csv");
    EXPECT_EQ(shipped.find('/'), std::string::npos) << shipped.substr(0, 200);
}
