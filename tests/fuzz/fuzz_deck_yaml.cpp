// libFuzzer target: any text as a deck file.  The loader must answer with a deck or a
// ConfigError, never crash, hang or trip a sanitizer.
#include <cstddef>
#include <cstdint>
#include <string>

#include "windloads/config/deck_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const auto deck = windloads::config::load_deck_text(text, "fuzz.yaml");
        (void)deck.lift_alpha.frequency_response(0.5);
    } catch (const windloads::config::ConfigError&) {
    } catch (const std::invalid_argument&) {  // a value the model refuses, caught by the loader's caller
    }
    return 0;
}
