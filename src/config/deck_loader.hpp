// Deck files (config/decks/*.yaml) -> aero::DeckAerodynamics.  Schema in config/decks/README.md.
#pragma once

#include <string>

#include "aero/deck.hpp"
#include "config/yaml_reader.hpp"

namespace windloads::config {

// Throws ConfigError naming file, line and key.
aero::DeckAerodynamics load_deck_file(const std::string& path);
aero::DeckAerodynamics load_deck_text(const std::string& yaml, const std::string& display_name);

}  // namespace windloads::config
