// libFuzzer target: any bit pattern as a stream of Motion samples (with a gust value) handed to a
// section's sample handling.  It must never crash, hang or trip a sanitizer, and a load that is
// not flagged invalid must be finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "windloads/config/deck_loader.hpp"
#include "nodes/section_service.hpp"

namespace {
const windloads::aero::SectionModel& model() {
    static const windloads::aero::SectionModel m([] {
        windloads::aero::SectionParameters p;
        p.deck = windloads::config::load_deck_file(WINDLOADS_CONFIG_DIR "/decks/akashi.yaml");
        p.mean_wind_speed = 40.0;
        return p;
    }());
    return m;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    windloads::nodes::SectionService service(model(), 10.0);
    constexpr std::size_t kRecord = sizeof(windloads_Motion) + 2 * sizeof(double);
    for (std::size_t at = 0; at + kRecord <= size; at += kRecord) {
        windloads_Motion m;
        double uw[2];
        std::memcpy(&m, data + at, sizeof m);
        std::memcpy(uw, data + at + sizeof m, sizeof uw);
        m.section_id = 1;
        if (const auto load = service.handle(m, uw[0], uw[1], 0)) {
            if (!(load->status & windloads_LOAD_INVALID_MASK) && m.iteration >= 0) {
                const double values[] = {load->drag, load->lift, load->moment};
                for (double v : values) {
                    if (!std::isfinite(v) && std::isfinite(uw[0]) && std::fabs(uw[0]) < 1e100 && std::fabs(uw[1]) < 1e100 &&
                        std::fabs(m.alpha) < 1e100 && std::fabs(m.hdot) < 1e100) {
                        std::abort();  // a load marked valid but not finite, from moderate inputs
                    }
                }
            }
        }
    }
    return 0;
}
