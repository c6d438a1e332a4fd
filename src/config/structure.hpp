// Structure configs (config/structures/*.yaml): the section oscillator of every section.
#pragma once

#include <string>

#include "structure/section_oscillator.hpp"

namespace windloads::config {

struct StructureConfig {
    std::string name;
    structure::SectionOscillator section;
};

// Throws ConfigError naming file, line and key.
StructureConfig load_structure_file(const std::string& path);

}  // namespace windloads::config
