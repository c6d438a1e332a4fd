// windloads-fit as a user runs it: files in, a deck fragment and plots out, errors naming row and column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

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

namespace {
// The report's row of one function: "name terms Phi(0) max|a_j| max b_j rms max [ill-conditioned]".
std::vector<std::string> report_row(const std::string& report, const std::string& name) {
    std::istringstream in(report);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind(name + " ", 0) != 0) continue;
        std::istringstream words(line);
        std::vector<std::string> w;
        for (std::string x; words >> x;) w.push_back(x);
        if (w.size() >= 7 && w[2] != "->" && std::isdigit(static_cast<unsigned char>(w[1][0]))) return w;
    }
    return {};
}

double largest_weight(const aero::IndicialFunction& f) {
    double w = 0.0;
    for (int j = 0; j < f.term_count(); ++j) w = std::max(w, std::abs(f.term(j).a));
    return w;
}
}  // namespace

// Issue 14: derivatives measured up to K = 8 (Theodorsen's plate with apparent mass): the report
// names each function's Phi(0) and largest |a_j| as the fragment has them, flags the fast lags,
// and a bounded fit prints what it costs and gives a deck that loads without a warning.
TEST(FitTool, ReportsPhi0AndLargestWeightAndWhatABoundCosts) {
    Dir d;
    const std::string plate = WINDLOADS_CONFIG_DIR "/flutter/flat_plate_theodorsen.csv";
    const std::vector<std::string> common{kFit, "--derivatives", plate, "--width", "38", "--lift-slope", "-6.283185307179586",
                                          "--moment-slope", "1.5707963267948966", "--terms", "4"};
    auto with = [&](std::vector<std::string> more) {
        auto a = common;
        a.insert(a.end(), more.begin(), more.end());
        return a;
    };
    const std::string statics = "static_coefficients:\n  valid_range_deg: [-6, 6]\n  polynomial: {drag: [0], lift: [0, -6.28], moment: [0, 1.57]}\n";
    ASSERT_EQ(run(with({"--out", d / "free.yaml"}), d / "free.log"), 0) << test_support::read_text(d / "free.log");
    const std::string report = test_support::read_text(d / "free.log");
    const auto free = config::load_deck_text(test_support::read_text(d / "free.yaml") + statics, "free.yaml");
    const std::pair<const char*, const aero::IndicialFunction*> functions[] = {
        {"lift_alpha", &free.lift_alpha}, {"lift_heave", &free.lift_heave}, {"moment_alpha", &free.moment_alpha},
        {"moment_heave", &free.moment_heave}};
    for (const auto& [name, f] : functions) {
        const auto row = report_row(report, name);
        ASSERT_GE(row.size(), 7u) << name << "\n" << report;
        double sum = 0.0;
        for (int j = 0; j < f->term_count(); ++j) sum += f->term(j).a;
        EXPECT_NEAR(std::stod(row[2]), 1.0 - sum, 1e-3 * std::abs(1.0 - sum)) << name;  // printed to 4 digits
        EXPECT_NEAR(std::stod(row[3]), largest_weight(*f), 1e-3 * largest_weight(*f)) << name;
    }
    // Fast lags: moment_alpha's Phi(0) is beyond 1e4 and flagged; moment_heave (T = C(k)) is not.
    EXPECT_GT(std::abs(std::stod(report_row(report, "moment_alpha")[2])), 1e4);
    EXPECT_EQ(report_row(report, "moment_alpha").back(), "ill-conditioned") << report;
    EXPECT_NE(report_row(report, "moment_heave").back(), "ill-conditioned") << report;
    EXPECT_NE(report.find("--max-weight"), std::string::npos) << report;  // the way out is named

    ASSERT_EQ(run(with({"--max-weight", "30", "--out", d / "bounded.yaml"}), d / "bounded.log"), 0)
        << test_support::read_text(d / "bounded.log");
    const std::string bounded_report = test_support::read_text(d / "bounded.log");
    EXPECT_NE(bounded_report.find("bounded fit (|a_j| <= 30): its cost in fit error, unbounded -> bounded"), std::string::npos)
        << bounded_report;
    const auto bounded = config::load_deck_text(test_support::read_text(d / "bounded.yaml") + statics, "bounded.yaml");
    for (const auto* f : {&bounded.lift_alpha, &bounded.lift_heave, &bounded.moment_alpha, &bounded.moment_heave}) {
        EXPECT_LE(largest_weight(*f), 30.0);
        EXPECT_FALSE(aero::is_ill_conditioned(*f));
    }
    // The cost line: unbounded RMS -> bounded RMS, the first as the free fit's own row says.
    std::istringstream in(bounded_report);
    bool found = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("moment_alpha ", 0) != 0 || line.find("->") == std::string::npos) continue;
        std::istringstream w(line);
        std::string name, arrow;
        double before = 0, after = 0;
        w >> name >> before >> arrow >> after;
        EXPECT_EQ(before, std::stod(report_row(report, "moment_alpha")[5])) << line;
        EXPECT_GT(after, before) << line;
        found = true;
    }
    EXPECT_TRUE(found) << bounded_report;

    EXPECT_EQ(run(with({"--max-phi0", "5", "--max-weight", "30"}), d / "both.log"), 2);
    EXPECT_NE(test_support::read_text(d / "both.log").find("give one of them"), std::string::npos);
    EXPECT_EQ(run(with({"--max-rate", "-1"}), d / "negative.log"), 2);
    EXPECT_NE(test_support::read_text(d / "negative.log").find("--max-rate: expected a decay rate > 0"), std::string::npos)
        << test_support::read_text(d / "negative.log");
}
