// The thesis' published validation tables (chapter VII.b, VII.c), transcribed to print beside ours.
#pragma once

#include <optional>
#include <string>

namespace windloads::tools {

struct PublishedResult {
    double flutter_amplitude, flutter_phase;  // "From the flutter derivatives"
    double program_amplitude, program_phase;  // "In output of the program" (its Fortran, ds 0.01, s_L 20)
};

// deck is "akashi" or "tsurumi", input "alpha" or "heave", output "lift" or "moment".
std::optional<PublishedResult> published_result(const std::string& deck, const std::string& input,
                                                const std::string& output, double k);

}  // namespace windloads::tools
