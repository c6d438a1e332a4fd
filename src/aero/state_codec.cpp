#include "aero/state_codec.hpp"

#include <cstring>
#include <type_traits>

namespace windloads::aero {

namespace {
constexpr std::uint32_t kMagic = 0x4B434C57;  // "WLCK"
constexpr std::uint32_t kVersion = 2;  // 2: the thesis scheme's running sums, linear steps after a discontinuity

struct Writer {
    std::vector<std::uint8_t> out;
    template <typename T>
    void put(const T& v) {
        static_assert(std::is_trivially_copyable<T>::value, "plain values only");
        const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
        out.insert(out.end(), p, p + sizeof(T));
    }
};

struct Reader {
    const std::vector<std::uint8_t>& in;
    std::size_t at = 0;
    template <typename T>
    void get(T& v) {
        static_assert(std::is_trivially_copyable<T>::value, "plain values only");
        if (at + sizeof(T) > in.size()) throw CheckpointError("checkpoint truncated");
        std::memcpy(&v, in.data() + at, sizeof(T));
        at += sizeof(T);
    }
};

std::uint64_t mix(std::uint64_t h, double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h ^= bits + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    return h;
}
}  // namespace

std::uint64_t state_fingerprint(const SectionParameters& p) {
    std::uint64_t h = 1469598103934665603ull;
    const IndicialFunction* fs[] = {&p.deck.lift_alpha, &p.deck.lift_heave, &p.deck.moment_alpha, &p.deck.moment_heave};
    for (const auto* f : fs) {
        for (int j = 0; j < f->term_count(); ++j) h = mix(mix(h, f->term(j).a), f->term(j).b);
    }
    for (double v : {p.deck.width, p.mean_wind_speed, p.static_angle, static_cast<double>(p.scheme),
                     static_cast<double>(p.interpolation), p.thesis.step, p.thesis.memory_length,
                     static_cast<double>(p.thesis.pairing), static_cast<double>(p.gust_admittance)}) {
        h = mix(h, v);
    }
    return h;
}

// Every plain field of the state, in file order: one list for writing and reading.
template <typename State, typename F>
void plain_fields(State& s, F&& f) {
    f(s.started);
    f(s.steps);
    f(s.time);
    f(s.memory);
    f(s.last_step);
    f(s.weights_step);
    f(s.weights_previous_step);
    f(s.linear_steps_left);
    f(s.weights);
    f(s.history.newest);
    f(s.history.stored);
}

std::vector<std::uint8_t> encode_state(const SectionState& s, std::uint64_t fingerprint, std::int64_t step) {
    Writer w;
    w.put(kMagic);
    w.put(kVersion);
    w.put(fingerprint);
    w.put(step);
    plain_fields(s, [&](const auto& v) { w.put(v); });
    for (const auto* values : {&s.history.samples, &s.history.sums}) {
        w.put(static_cast<std::uint64_t>(values->size()));
        for (double x : *values) w.put(x);
    }
    return w.out;
}

SectionState decode_state(const std::vector<std::uint8_t>& bytes, std::uint64_t fingerprint, std::int64_t& step) {
    Reader r{bytes};
    std::uint32_t magic = 0, version = 0;
    std::uint64_t print = 0;
    r.get(magic);
    r.get(version);
    if (magic != kMagic) throw CheckpointError("not a windloads checkpoint");
    if (version != kVersion) throw CheckpointError("checkpoint version " + std::to_string(version) + ", expected " + std::to_string(kVersion));
    r.get(print);
    if (print != fingerprint) throw CheckpointError("the checkpoint belongs to another section or model");
    SectionState s;
    r.get(step);
    plain_fields(s, [&](auto& v) { r.get(v); });
    for (auto* values : {&s.history.samples, &s.history.sums}) {
        std::uint64_t n = 0;
        r.get(n);
        if (n > bytes.size()) throw CheckpointError("checkpoint history size out of range");
        values->resize(n);
        for (auto& x : *values) r.get(x);
    }
    if (r.at != bytes.size()) throw CheckpointError("checkpoint has trailing bytes");
    return s;
}

}  // namespace windloads::aero
