// Configs named from anywhere: beside the naming file, in $WINDLOADS_CONFIG_PATH, in the shipped
// configs; errors that list every place looked; data found relative to the library.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "config/span.hpp"
#include "windloads/config/deck_loader.hpp"
#include "windloads/config/search_path.hpp"

using namespace windloads;
namespace fs = std::filesystem;

namespace {

// A folder of this test with its environment variables restored at the end.
struct Sandbox {
    fs::path dir = fs::temp_directory_path() / ("windloads_search_" + std::to_string(::getpid()));
    Sandbox() {
        fs::remove_all(dir);
        fs::create_directories(dir);
        unsetenv("WINDLOADS_CONFIG_PATH");
        unsetenv("WINDLOADS_DATA_DIR");
    }
    ~Sandbox() {
        unsetenv("WINDLOADS_CONFIG_PATH");
        unsetenv("WINDLOADS_DATA_DIR");
        fs::remove_all(dir);
    }
    fs::path write(const fs::path& relative, const std::string& text) const {
        fs::create_directories((dir / relative).parent_path());
        std::ofstream(dir / relative) << text;
        return dir / relative;
    }
};

// The shipped Akashi deck with another width, to tell which file was taken.
std::string akashi_with_width(double width) {
    std::ifstream in(std::string(WINDLOADS_CONFIG_DIR) + "/decks/akashi.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find("width: 35.5");
    text.replace(at, std::string("width: 35.5").size(), "width: " + std::to_string(width));
    return text;
}

std::string span_naming(const std::string& deck) {
    return "name: mine\ntime_step: 0.01\nsteps: 10\nmotion: {kind: harmonic, dof: alpha, amplitude: 0.01, frequency_hz: 0.2}\n"
           "sections:\n  - {id: 1, y: 0, deck: " + deck + ", influence_length: 10, mean_wind_speed: 30}\n";
}

}  // namespace

TEST(SearchPath, NamesAndPathsAreTold) {
    EXPECT_TRUE(config::is_config_name("akashi"));
    EXPECT_TRUE(config::is_config_name("my_deck-2"));
    EXPECT_FALSE(config::is_config_name("akashi.yaml"));
    EXPECT_FALSE(config::is_config_name("../decks/akashi"));
    EXPECT_FALSE(config::is_config_name("/abs/akashi"));
    EXPECT_FALSE(config::is_config_name(""));
}

TEST(SearchPath, TheDataIsFoundBesideTheLibraryAndHoldsTheShippedConfigs) {
    Sandbox box;
    // The build tree is laid out like an installed one: lib/../share/windloads/config.
    EXPECT_TRUE(fs::is_regular_file(config::shipped_configs() / "decks" / "akashi.yaml")) << config::shipped_configs();
    EXPECT_TRUE(fs::is_regular_file(config::data_directory() / "plots" / "plot_span.py"));
    EXPECT_EQ(config::find_config(config::ConfigKind::dds, "loopback"), config::shipped_configs() / "dds" / "loopback.xml");
}

TEST(SearchPath, ASpanOutsideTheRepositoryNamesAShippedDeck) {
    Sandbox box;
    const auto span = config::load_span_file(box.write("elsewhere/my_span.yaml", span_naming("akashi")).string());
    EXPECT_EQ(span.sections[0].deck.name, "Akashi Kaikyo Bridge");
    EXPECT_EQ(fs::path(span.sections[0].deck_file), config::shipped_configs() / "decks" / "akashi.yaml");
}

TEST(SearchPath, TheFileBesideWinsOverTheConfigPathWhichWinsOverTheShippedOne) {
    Sandbox box;
    const auto span_file = box.write("project/my_span.yaml", span_naming("akashi")).string();
    box.write("path_a/decks/akashi.yaml", akashi_with_width(11.0));
    box.write("path_b/akashi.yaml", akashi_with_width(22.0));
    EXPECT_DOUBLE_EQ(config::load_span_file(span_file).sections[0].deck.width, 35.5);  // shipped

    setenv("WINDLOADS_CONFIG_PATH", (box.dir / "path_b").c_str(), 1);  // F/NAME.yaml
    EXPECT_DOUBLE_EQ(config::load_span_file(span_file).sections[0].deck.width, 22.0);
    setenv("WINDLOADS_CONFIG_PATH", ((box.dir / "path_a").string() + ":" + (box.dir / "path_b").string()).c_str(), 1);
    EXPECT_DOUBLE_EQ(config::load_span_file(span_file).sections[0].deck.width, 11.0);  // first folder first

    box.write("decks/akashi.yaml", akashi_with_width(33.0));  // project/../decks, as in the shipped tree
    EXPECT_DOUBLE_EQ(config::load_span_file(span_file).sections[0].deck.width, 33.0);
    box.write("project/akashi.yaml", akashi_with_width(44.0));  // right beside the span
    EXPECT_DOUBLE_EQ(config::load_span_file(span_file).sections[0].deck.width, 44.0);
}

TEST(SearchPath, AMissingNameNamesFileLineKeyAndEveryPlaceLooked) {
    Sandbox box;
    setenv("WINDLOADS_CONFIG_PATH", (box.dir / "mine").c_str(), 1);
    const auto span_file = box.write("project/my_span.yaml", span_naming("no_such_deck")).string();
    std::string message;
    try {
        config::load_span_file(span_file);
    } catch (const config::ConfigError& e) {
        message = e.what();
    }
    EXPECT_NE(message.find(span_file + ":6: sections[0].deck: no deck named 'no_such_deck' (looked in: "), std::string::npos)
        << message;
    for (const auto& place : config::config_candidates(config::ConfigKind::deck, "no_such_deck", span_file)) {
        EXPECT_NE(message.find(place.string()), std::string::npos) << place << " not in: " << message;
    }
    EXPECT_EQ(config::config_candidates(config::ConfigKind::deck, "no_such_deck", span_file).size(), 5u);
}

TEST(SearchPath, TheWindConfigOfASpanIsFoundByNameToo) {
    Sandbox box;
    const auto span_file =
        box.write("s.yaml", span_naming("tsurumi") + "gust: {source: dds, wind: open_terrain}\n").string();
    EXPECT_EQ(fs::path(config::load_span_file(span_file).wind_file), config::shipped_configs() / "wind" / "open_terrain.yaml");
}

TEST(SearchPath, ASpanAndADeckAreLoadedByNameFromACommandLine) {
    Sandbox box;
    EXPECT_EQ(config::load_span("akashi_8").sections.size(), 8u);
    EXPECT_DOUBLE_EQ(config::load_deck("tsurumi").width, config::load_deck_file(WINDLOADS_CONFIG_DIR "/decks/tsurumi.yaml").width);
    const auto here = fs::current_path();
    fs::current_path(box.dir);  // a name in the current folder is taken first
    box.write("akashi_8.yaml", span_naming("akashi"));
    EXPECT_EQ(config::load_span("akashi_8").sections.size(), 1u);
    fs::current_path(here);
    try {
        config::load_deck("nothing_of_that_name");
        ADD_FAILURE() << "no error";
    } catch (const config::ConfigError& e) {
        const auto in_current_folder = (fs::current_path() / "nothing_of_that_name.yaml").string();
        EXPECT_NE(std::string(e.what()).find("no deck named 'nothing_of_that_name' (looked in: " + in_current_folder + ", "),
                  std::string::npos)
            << e.what();
    }
}

TEST(SearchPath, WindloadsDataDirMovesTheShippedConfigs) {
    Sandbox box;
    box.write("data/config/decks/only_here.yaml", akashi_with_width(5.0));
    setenv("WINDLOADS_DATA_DIR", (box.dir / "data").c_str(), 1);
    EXPECT_EQ(config::data_directory(), box.dir / "data");
    EXPECT_DOUBLE_EQ(config::load_deck("only_here").width, 5.0);
    EXPECT_THROW(config::load_deck("akashi"), config::ConfigError);  // the shipped folder is the one named
}
