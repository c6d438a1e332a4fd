// Time-stamped gust samples of one section, oldest first, and the gust at a motion's time by
// linear interpolation (exact at a sample's own time).  The gust generator runs ahead, so its
// samples wait here until a motion step needs them.
#pragma once

#include <deque>

namespace windloads::wind {

struct GustSample {
    double time, u, w;  // [s], [m/s], [m/s] (w positive up)
};

class GustBuffer {
public:
    // Samples must come in increasing time; a sample not later than the newest is dropped.
    void add(const GustSample& g) {
        if (!samples_.empty() && g.time <= samples_.back().time) return;
        samples_.push_back(g);
    }
    bool covers(double t) const { return !samples_.empty() && samples_.front().time <= t && samples_.back().time >= t; }
    // The gust at t (covers(t) must hold); drops the samples older than the pair around t.
    GustSample at(double t) {
        while (samples_.size() > 2 && samples_[1].time <= t) samples_.pop_front();
        const auto& a = samples_[0];
        if (samples_.size() == 1 || t <= a.time) return a;
        const auto& b = samples_[1];
        const double f = (t - a.time) / (b.time - a.time);
        return {t, a.u + f * (b.u - a.u), a.w + f * (b.w - a.w)};
    }

private:
    std::deque<GustSample> samples_;
};

}  // namespace windloads::wind
