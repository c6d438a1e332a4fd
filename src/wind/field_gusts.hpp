// The gust every section of a span sees, computed in this process the way a section node pairs
// the gust node's samples with a motion: the field's samples up to the first at or after t go
// into the section's GustBuffer, which interpolates at t.  For in-process runs and replays that
// equal the networked ones bit for bit.  Times must not decrease.
#pragma once

#include <cstdint>
#include <vector>

#include "wind/gust_buffer.hpp"
#include "windloads/wind/turbulence_field.hpp"

namespace windloads::wind {

class FieldGusts {
public:
    explicit FieldGusts(TurbulenceField field) : field_(std::move(field)), buffers_(field_.point_count()) {}
    // The gust at point (section) i at time t [s].
    GustSample at(std::size_t i, double t) {
        const double dt = field_.time_step();
        while (next_ == 0 || static_cast<double>(next_ - 1) * dt < t) {  // until a sample at or after t
            field_.sample(next_, values_);
            for (std::size_t k = 0; k < buffers_.size(); ++k) buffers_[k].add({static_cast<double>(next_) * dt, values_[k].u, values_[k].w});
            ++next_;
        }
        const auto g = buffers_[i].at(t);
        buffers_[i].forget_before(t);
        return g;
    }

private:
    TurbulenceField field_;
    std::vector<GustBuffer> buffers_;
    std::vector<GustValue> values_;
    std::int64_t next_ = 0;
};

}  // namespace windloads::wind
