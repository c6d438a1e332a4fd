// What the monitor knows of a running span, fed the samples it reads (Load, Motion, Gust,
// Heartbeat, Timing) and turned into the JSON the page gets: the span's layout once, then a frame
// about 30 times a second with each plot's decimated point since the previous frame, and, every
// few frames, the nodes, the time master's timing and its steps and iterations.  No DDS here: the
// wire types are plain structs, time is the caller's clock, so every part is tested alone.
#pragma once

#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/span.hpp"
#include "monitor/decimator.hpp"
#include "monitor/iteration_stats.hpp"
#include "monitor/json.hpp"
#include "monitor/node_table.hpp"
#include "windloads.h"

namespace windloads::monitor {

struct SectionLayout {
    int id = 0;
    double y = 0.0;                 // [m] spanwise
    std::string deck;
    double width = 1.0;             // B [m]
    double influence_length = 1.0;  // [m]
    double wind_speed = 0.0;        // U [m/s]
    double static_angle = 0.0;      // [rad]
};

struct SpanLayout {
    std::string name;
    int domain = 0;
    double time_step = 0.0;  // [s]
    long steps = 0;          // the span's own number of steps (the time master may be given another)
    bool gust = false;       // the gust comes over DDS
    std::string pacing;      // lock_step, fixed_rate (the span's; --pacing may change it)
    double rate_hz = 0.0;
    std::vector<SectionLayout> sections;
};

SpanLayout layout_of(const config::SpanConfig& span, int domain);

// The columns of the points in a frame (also in the layout JSON, so the page reads them by name).
std::vector<std::string> load_columns();
std::vector<std::string> motion_columns();
std::vector<std::string> gust_columns();

// The span's own forced motion of section `id` at time t, as windloads-motion sends it (a pure
// function of the span config): out = h, alpha, hdot, alphadot; false for an unknown section.
using MotionModel = std::function<bool(int id, double t, double out[4])>;

// Where the motion the page shows comes from.  Reading every section's Motion costs the time
// master one more send per section and step, on its critical path (measured: -15 to -25% of the
// default span's lock-step rate), so the monitor reads one section's (the reference section,
// the span's first) and, while those samples are exactly the span's forced motion, computes the
// others' from the span config at each load's time: the same numbers the time master sent.
// A sample that differs, or a trial, commit or rollback (a structural solver), makes the source
// the topic for good: the caller then reads every section's Motion.
enum class MotionSource { unknown, span, topic };
const char* motion_source_name(MotionSource s);  // "unknown", "span", "topic"

class MonitorState {
public:
    // lease: a node silent for longer is lost; frame_rate: the frames per second the caller makes
    // (to say in the layout); nodes_every: the nodes, timing and iterations go in every n-th frame.
    MonitorState(SpanLayout layout, double lease, double frame_rate, int nodes_every = 5);

    void load(const windloads_Load& l);
    void motion(const windloads_Motion& m);
    void gust(const windloads_Gust& g);
    void heartbeat(const windloads_Heartbeat& b, double now);
    void timing(const windloads_Timing& t, double now);
    // Without a model the motion always comes from the topic.
    void set_motion_model(MotionModel model) { model_ = std::move(model); }
    MotionSource motion_source() const { return motion_source_; }
    int reference_section() const { return reference_section_; }

    // {"span":..., "sections":[...], "load_columns":[...], ...}: sent once to every page.
    std::string layout_json() const;
    // The next frame: the points since the previous frame, and (every nodes_every-th frame, and
    // the first) the steps per second and the status (see state_json).
    std::string frame(double now);
    // The status in one object (for /api/state): the newest step, where the motion comes from,
    // the counts per section, the nodes, timing and iterations.
    std::string state_json(double now);

    // The nodes' status changes up to `now` since the previous call (NodeTable::take_changes).
    std::vector<NodeChange> node_changes(double now) {
        nodes_.update(now);
        return nodes_.take_changes();
    }
    long long loads_seen() const { return loads_seen_; }
    // Steps seen in the loads: the newest minus the oldest committed step of any section, plus 1.
    long long steps_seen() const { return first_step_ < 0 ? 0 : last_step_ - first_step_ + 1; }

private:
    struct Section {
        SectionLayout layout;
        Decimator loads{13, 3}, motion{4, 2}, gust{2, 2};
        long long loads_seen = 0, invalid = 0, trials = 0, motions_seen = 0, gusts_seen = 0;
        long long last_step = -1;
        std::uint32_t status_seen = 0;  // every Load.status bit seen
        std::optional<windloads_Motion> trial;  // the newest trial's motion, committed with the step
    };
    Section* section(int id);
    void write_points(JsonWriter& j, const char* key, Decimator Section::*decimator);
    void write_status(JsonWriter& j, double now);
    void write_nodes(JsonWriter& j, double now);
    void write_timing(JsonWriter& j, double now) const;
    void write_iterations(JsonWriter& j) const;
    double steps_per_second(double now);

    SpanLayout layout_;
    double frame_rate_;
    int nodes_every_;
    std::vector<Section> sections_;
    NodeTable nodes_;
    IterationStats iterations_;
    int reference_section_ = 0;  // the section whose Motion samples the iterations are counted on
    MotionModel model_;
    MotionSource motion_source_ = MotionSource::unknown;
    std::optional<windloads_Timing> timing_;
    double timing_at_ = 0.0;
    long long frames_ = 0, loads_seen_ = 0, first_step_ = -1, last_step_ = -1;
    std::deque<std::pair<double, long long>> step_history_;  // (now, last_step_) over the last few seconds
};

}  // namespace windloads::monitor
