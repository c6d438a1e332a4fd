// SectionState <-> bytes, for checkpoints: exact (every double's bits), versioned, and tied to the
// parameters it was made with so that a checkpoint of another section or model is refused.
// Bytes only: files are the caller's.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "windloads/aero/section_model.hpp"

namespace windloads::aero {

struct CheckpointError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A fingerprint of the parameters that shape the state (deck functions, U, B, scheme, steps).
std::uint64_t state_fingerprint(const SectionParameters& p);

std::vector<std::uint8_t> encode_state(const SectionState& state, std::uint64_t fingerprint, std::int64_t step);
// Throws CheckpointError on a bad or foreign buffer.
SectionState decode_state(const std::vector<std::uint8_t>& bytes, std::uint64_t fingerprint, std::int64_t& step);

}  // namespace windloads::aero
