#include "monitor/decimator.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace windloads::monitor {

Decimator::Decimator(std::size_t channels, std::size_t ranged) : channels_(channels), ranged_(ranged) {
    if (ranged > channels) throw std::invalid_argument("Decimator: more ranged channels than channels");
    point_.last.assign(channels_, 0.0);
    point_.min.assign(ranged_, std::numeric_limits<double>::quiet_NaN());
    point_.max.assign(ranged_, std::numeric_limits<double>::quiet_NaN());
}

void Decimator::add(double time, long long step, const double* values) {
    point_.time = time;
    point_.step = step;
    ++point_.samples;
    for (std::size_t c = 0; c < channels_; ++c) point_.last[c] = values[c];
    for (std::size_t c = 0; c < ranged_; ++c) {
        const double v = values[c];
        if (!std::isfinite(v)) continue;
        // NaN until the first finite value: the comparisons below are false for NaN.
        if (!(point_.min[c] <= v)) point_.min[c] = v;
        if (!(point_.max[c] >= v)) point_.max[c] = v;
    }
}

std::optional<DecimatedPoint> Decimator::flush() {
    if (point_.samples == 0) return std::nullopt;
    DecimatedPoint out = point_;
    point_.samples = 0;
    point_.min.assign(ranged_, std::numeric_limits<double>::quiet_NaN());
    point_.max.assign(ranged_, std::numeric_limits<double>::quiet_NaN());
    return out;
}

}  // namespace windloads::monitor
