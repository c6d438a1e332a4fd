// Time-stamped gust samples of one section, oldest first, and the gust at a motion's time by
// linear interpolation between the samples around it (exactly a sample at that sample's time).
// The gust generator runs ahead, so its samples wait here until a motion step needs them; the
// older ones stay until forget_before() (a rolled-back step needs its gust again).  The result
// depends only on the two samples around t, never on how many came after them: a section node
// and an in-process replay of it give the same bits however far ahead the generator ran.
#pragma once

#include <algorithm>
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
    // The gust at t (covers(t) must hold).
    GustSample at(double t) const {
        const auto b = std::lower_bound(samples_.begin(), samples_.end(), t,
                                        [](const GustSample& s, double time) { return s.time < time; });
        if (b->time == t || b == samples_.begin()) return *b;
        const auto& a = *(b - 1);
        const double f = (t - a.time) / (b->time - a.time);
        return {t, a.u + f * (b->u - a.u), a.w + f * (b->w - a.w)};
    }
    // Drops the samples no time >= t needs.
    void forget_before(double t) {
        while (samples_.size() > 1 && samples_[1].time <= t) samples_.pop_front();
    }

private:
    std::deque<GustSample> samples_;
};

}  // namespace windloads::wind
