// The command-line options every executable shares: repeatable options, lists, choices, numbers.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/args.hpp"

using windloads::cli::Args;
using windloads::cli::UsageError;

namespace {

Args parse(std::vector<std::string> words) {
    std::vector<char*> argv{const_cast<char*>("prog")};
    for (auto& w : words) argv.push_back(w.data());
    return Args(static_cast<int>(argv.size()), argv.data(), "usage", {"--deck", "--k", "--mode", "--n"}, {"--quiet"});
}

}  // namespace

TEST(Args, RepeatedOptionsKeepEveryValueInOrder) {
    const auto a = parse({"--deck", "akashi", "--quiet", "--deck", "tsurumi"});
    EXPECT_EQ(a.all("--deck"), (std::vector<std::string>{"akashi", "tsurumi"}));
    EXPECT_EQ(a.value("--deck"), "tsurumi");
    EXPECT_TRUE(a.has("--quiet"));
    EXPECT_TRUE(a.all("--k").empty());
}

TEST(Args, ListsChoicesAndPositiveNumbersAreCheckedNamingTheOption) {
    const auto a = parse({"--k", "0.2,0.5,1", "--mode", "exact,thesis", "--n", "-3"});
    EXPECT_EQ(a.positives("--k", {}), (std::vector<double>{0.2, 0.5, 1.0}));
    EXPECT_EQ(a.list("--mode", {}, {"exact", "thesis"}), (std::vector<std::string>{"exact", "thesis"}));
    EXPECT_EQ(a.list("--deck", {"x"}), (std::vector<std::string>{"x"}));  // absent: the fallback
    EXPECT_EQ(a.positives("--deck", {7.0}), (std::vector<double>{7.0}));
    EXPECT_EQ(a.number("--n", 0.0), -3.0);
    auto message = [](const auto& call) {
        try {
            call();
        } catch (const UsageError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message([&] { a.positive("--n", 1.0); }).find("--n: expected a number > 0"), std::string::npos);
    EXPECT_NE(message([&] { a.choice("--mode", {"exact", "thesis"}, "exact"); }).find("--mode: expected exact or thesis, got 'exact,thesis'"),
              std::string::npos);
    EXPECT_NE(message([&] { a.list("--mode", {}, {"exact"}); }).find("got 'thesis'"), std::string::npos);
    const auto b = parse({"--k", "0.5,0,x", "--mode", ","});
    EXPECT_NE(message([&] { b.positives("--k", {}); }).find("--k: expected numbers > 0, got '0'"), std::string::npos);
    EXPECT_NE(message([&] { b.list("--mode", {"a"}); }).find("--mode: an empty list"), std::string::npos);
    EXPECT_NE(message([&] { parse({"--k"}); }).find("--k needs a value"), std::string::npos);
    EXPECT_NE(message([&] { parse({"--bogus"}); }).find("unknown option '--bogus'"), std::string::npos);
}
