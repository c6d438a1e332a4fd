#include "config/structure.hpp"

#include "config/yaml_reader.hpp"

namespace windloads::config {

static StructureConfig load_structure_file_unguarded(const std::string& path) {
    const YAML::Node root = parse_yaml_file(path);
    MapReader r(root, path, "");
    StructureConfig c;
    c.name = r.text("name");
    r.optional("description");
    auto& s = c.section;
    s.mass = r.positive("mass");
    s.inertia = r.positive("inertia");
    s.heave_frequency = r.positive("heave_frequency");
    s.pitch_frequency = r.positive("pitch_frequency");
    for (const auto& [key, target] : {std::pair<const char*, double*>{"heave_damping", &s.heave_damping}, {"pitch_damping", &s.pitch_damping}}) {
        const YAML::Node n = r.required(key);
        *target = to_number(n, r, key);
        if (*target < 0.0 || *target >= 1.0) r.fail(n, key, "expected a damping ratio in [0, 1)");
    }
    r.finish();
    return c;
}

StructureConfig load_structure_file(const std::string& path) {
    return reading(path, [&] { return load_structure_file_unguarded(path); });
}

}  // namespace windloads::config
