// Where configs are found, so that a span file, a script or a solver anywhere on the machine can
// name a shipped deck ("akashi"), its own decks, or a file.
//
// A value with a folder or an extension ("../decks/my_deck.yaml", "my_deck.yaml") is a path: relative
// to the folder of the file that names it (the current folder for a command line or an API call).
// A bare name ("akashi") is looked up, first match wins:
//   1. beside the file that names it: FOLDER/NAME.EXT and FOLDER/../KIND/NAME.EXT (a span in
//      spans/ naming a deck in decks/, as the shipped tree is laid out); the current folder for a
//      command line or an API call;
//   2. in each folder F of $WINDLOADS_CONFIG_PATH (separated by ':'): F/KIND/NAME.EXT, F/NAME.EXT;
//   3. in the shipped configs: data_directory()/config/KIND/NAME.EXT.
// Not found: a ConfigError that lists every place it looked.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace windloads::config {

enum class ConfigKind { deck, span, wind, structure, dds, flutter };

// The folder (decks, spans, wind, structures, dds, flutter) and extension (.yaml, .xml, .csv) of a kind.
const char* kind_folder(ConfigKind kind);
const char* kind_extension(ConfigKind kind);

// True for a bare name (no folder, no extension), which find_config looks up.
bool is_config_name(const std::string& value);

// The file a value stands for; naming_file is the file whose key holds the value ("" for a
// command line or an API call).  Throws ConfigError: "no deck named 'x' (looked in: ...)" or
// "PATH: no such file"; the caller adds file, line and key.
std::filesystem::path find_config(ConfigKind kind, const std::string& value, const std::string& naming_file = "");

// Every place find_config looks for a bare name, in order.
std::vector<std::filesystem::path> config_candidates(ConfigKind kind, const std::string& name,
                                                     const std::string& naming_file = "");

// The installed data (share/windloads: config/, plots/, idl/, launch_scripts/): $WINDLOADS_DATA_DIR
// when set, else found relative to this library's own file, so an installed tree that is copied
// or moved keeps finding its data.  Nothing depends on the source path.
std::filesystem::path data_directory();

// The shipped configs, data_directory()/config.
std::filesystem::path shipped_configs();

}  // namespace windloads::config
