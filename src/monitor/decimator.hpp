// Decimation of a stream of samples to what a screen shows: the monitor flushes every plot about
// 30 times a second of wall clock, and each flush gives at most one point, whatever the step rate:
// the last sample's values (every channel), and the smallest and largest value since the previous
// flush of the first `ranged` channels, so that a peak between two points is not lost (the page
// draws them as a band).  At fewer than 30 samples a second every sample is a point.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace windloads::monitor {

struct DecimatedPoint {
    double time = 0.0;        // the last sample's
    long long step = 0;       // the last sample's
    std::size_t samples = 0;  // how many samples the point stands for
    std::vector<double> last; // every channel of the last sample
    std::vector<double> min;  // the ranged channels: smallest since the previous flush
    std::vector<double> max;  //                      largest
};

class Decimator {
public:
    Decimator(std::size_t channels, std::size_t ranged);
    // values: `channels` numbers.  A value that is not finite does not enter the range.
    void add(double time, long long step, const double* values);
    bool empty() const { return point_.samples == 0; }
    // The point since the previous flush, or nothing when no sample came.
    std::optional<DecimatedPoint> flush();
    std::size_t channels() const { return channels_; }
    std::size_t ranged() const { return ranged_; }

private:
    std::size_t channels_, ranged_;
    DecimatedPoint point_;
};

}  // namespace windloads::monitor
