#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "config/flutter_csv.hpp"
#include "config/yaml_reader.hpp"
#include "test_support.hpp"

using namespace windloads;
namespace fs = std::filesystem;

namespace {
std::string write(const std::string& name, const std::string& text) { return test_support::write_temp_file("fcsv", name, text).string(); }
}  // namespace

TEST(FlutterCsv, ReadsKOrSmallKAndColumnsInAnyOrder) {
    const auto a = config::load_flutter_csv(write("a.csv", "# sign convention: Scanlan\nK,H1,H2,H3,H4,A1,A2,A3,A4\n0.8,1,2,3,4,5,6,7,8\n"));
    const auto b = config::load_flutter_csv(write("b.csv", "# Sign Convention: SCANLAN\nk,A4*,A3*,A2*,A1*,H4*,H3*,H2*,H1*\n0.4,8,7,6,5,4,3,2,1\n"));
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(b.size(), 1u);
    EXPECT_DOUBLE_EQ(a[0].reduced_frequency, 0.4);  // K = 2k
    EXPECT_DOUBLE_EQ(b[0].reduced_frequency, 0.4);
    EXPECT_EQ(a[0].H, b[0].H);
    EXPECT_EQ(a[0].A, b[0].A);
    EXPECT_DOUBLE_EQ(a[0].H[2], 3.0);
    EXPECT_DOUBLE_EQ(a[0].A[3], 8.0);
}

TEST(FlutterCsv, WriteThenReadIsExact) {
    aero::FlutterDerivatives fd;
    fd.reduced_frequency = 0.123456789;
    fd.H = {-1.0 / 3.0, 2.5, -7.25, 1e-9};
    fd.A = {0.1, -0.2, 0.3, -0.4};
    const auto path = write("w.csv", "");
    config::write_flutter_csv(path, {fd}, "test");
    const auto back = config::load_flutter_csv(path);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_DOUBLE_EQ(back[0].reduced_frequency, fd.reduced_frequency);
    EXPECT_EQ(back[0].H, fd.H);
    EXPECT_EQ(back[0].A, fd.A);
}

TEST(FlutterCsv, RejectsOtherConventionsDuplicatesAndDisorder) {
    auto error = [](const std::string& text) {
        try {
            config::load_flutter_csv(write("e.csv", text));
        } catch (const config::ConfigError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(error("# sign convention: lift positive up\nK,H1\n").find("e.csv:1: only Scanlan"), std::string::npos);
    EXPECT_NE(error("# sign convention: Scanlan\nK,H1,H1,H3,H4,A1,A2,A3,A4\n").find("column H1 appears twice"), std::string::npos);
    EXPECT_NE(error("# sign convention: Scanlan\nK,H1,H2,H3,A1,A2,A3,A4\n").find("column H4 is missing"), std::string::npos);
    EXPECT_NE(error("# sign convention: Scanlan\nK,H1,H2,H3,H4,A1,A2,A3,A4\n0.4,1,2,3,4,5,6,7,8\n0.4,1,2,3,4,5,6,7,8\n")
                  .find("e.csv:4: column K: frequencies must increase"),
              std::string::npos);
    EXPECT_NE(error("# sign convention: Scanlan\nK,H1,H2,H3,H4,A1,A2,A3,A4\n0.4,1,2,3\n").find("e.csv:3: expected 9 values, got 4"),
              std::string::npos);
    EXPECT_NE(error("# sign convention: Scanlan\nomega,H1,H2,H3,H4,A1,A2,A3,A4\n").find("first column must be K"), std::string::npos);
}
