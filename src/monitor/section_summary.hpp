// What a section node tells a live view: the SectionSummary topic (idl/windloads.idl), about 30
// a second of wall clock whatever the step rate.  Fed every Motion the section handled with the
// Load it answered, it keeps the newest committed step's load, motion and gust with the range
// of each ranged channel since the previous summary (monitor::Decimator), and the run's
// counters: loads, invalid loads, trials, rollbacks, iterations per step (IterationStats).
// No DDS, no clock: the section node decides when to take one (see SummaryClock).
//
// Why at the section and not in the monitor: a monitor that reads every step's Load costs each
// section one more send per step, and reading every section's Motion costs the time master one
// more per section and step, all on the lock-step loop's critical path (measured: about -10% of
// the default span's steps/s with the monitor reading Load and one section's Motion,
// docs/results.md "Cost of the monitor").  A summary costs a send per section per frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "monitor/decimator.hpp"
#include "monitor/iteration_stats.hpp"
#include "windloads.h"

namespace windloads::monitor {

// The names of a summary's channels, in the order of its arrays (load[], motion[], gust[]; the
// ranged ones first): what a monitor's columns are called.
const std::vector<std::string>& summary_load_channels();
const std::vector<std::string>& summary_motion_channels();
const std::vector<std::string>& summary_gust_channels();

class SectionSummaryBuilder {
public:
    explicit SectionSummaryBuilder(int section_id);

    // A motion the section handled, the gust it computed the load with (u, w) and its answer
    // (nullptr: none, a duplicate or out-of-order step).  What goes into the point: a step's
    // committed load (an explicit step's, a held start's or a commit's; a commit's motion and
    // gust are its last trial's), when valid.  A step answered again (a restarted source asks
    // twice) is not counted twice.
    void handled(const windloads_Motion& m, double u, double w, const windloads_Load* load);

    // Something to tell since the previous take: a point, or a counter that changed.
    bool has_news() const { return news_; }
    // The summary since the previous take (samples 0: no step committed since).
    windloads_SectionSummary take();

private:
    void committed(const windloads_Load& l, const windloads_Motion& motion, double u, double w);

    Decimator loads_, motion_, gust_;
    IterationStats iterations_;
    struct Trial {
        windloads_Motion motion;
        double u, w;
    };
    std::optional<Trial> trial_;  // the newest trial: its motion and gust are the step's at the commit
    windloads_SectionSummary out_{};
    bool news_ = false;
};

// When a section sends its next summary: at most SUMMARY_RATE_HZ a second, and only with news.
class SummaryClock {
public:
    explicit SummaryClock(double rate_hz = windloads_SUMMARY_RATE_HZ) : period_(1.0 / rate_hz) {}
    // True when a summary with news may go out at `now`; then the next may go one period later.
    bool due(double now);
    // Seconds until the next may go (0: now), for a wait that must not sleep past it.
    double until_next(double now) const { return next_ > now ? next_ - now : 0.0; }

private:
    double period_;
    double next_ = 0.0;
};

}  // namespace windloads::monitor
