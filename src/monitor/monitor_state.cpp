#include "monitor/monitor_state.hpp"

#include <algorithm>
#include <cmath>

namespace windloads::monitor {

SpanLayout layout_of(const config::SpanConfig& span, int domain) {
    SpanLayout l;
    l.name = span.name;
    l.domain = domain;
    l.time_step = span.time_step;
    l.steps = span.steps;
    l.gust = span.gust_from_dds;
    l.pacing = span.motion.pacing == config::Pacing::fixed_rate ? "fixed_rate" : "lock_step";
    l.rate_hz = span.motion.rate_hz;
    for (const auto& s : span.sections) {
        SectionLayout sl;
        sl.id = s.id;
        sl.y = s.y;
        sl.deck = s.deck.name;
        sl.width = s.deck.width;
        sl.influence_length = s.influence_length;
        sl.wind_speed = s.mean_wind_speed;
        sl.static_angle = s.static_angle;
        l.sections.push_back(sl);
    }
    return l;
}

namespace {
// The channels of each decimator, the ranged ones (min and max kept) first.
const std::vector<std::string> kLoadChannels = {"lift", "moment", "drag",
                                                "lift_quasi_static", "lift_self_excited", "lift_buffeting",
                                                "moment_quasi_static", "moment_self_excited", "moment_buffeting",
                                                "drag_quasi_static", "drag_self_excited", "drag_buffeting",
                                                "effective_angle"};
const std::vector<std::string> kMotionChannels = {"h", "alpha", "hdot", "alphadot"};
const std::vector<std::string> kGustChannels = {"u", "w"};

std::vector<std::string> columns(const std::vector<std::string>& channels, std::size_t ranged) {
    std::vector<std::string> c{"section", "time", "step", "samples"};
    c.insert(c.end(), channels.begin(), channels.end());
    for (std::size_t i = 0; i < ranged; ++i) {
        c.push_back(channels[i] + "_min");
        c.push_back(channels[i] + "_max");
    }
    return c;
}

void write_point(JsonWriter& j, int id, const DecimatedPoint& p) {
    j.begin_array().integer(id).number(p.time).integer(p.step).integer(static_cast<long long>(p.samples));
    for (double v : p.last) j.number(v);
    for (std::size_t i = 0; i < p.min.size(); ++i) j.number(p.min[i]).number(p.max[i]);
    j.end_array();
}

void write_strings(JsonWriter& j, const std::vector<std::string>& v) {
    j.begin_array();
    for (const auto& s : v) j.string(s);
    j.end_array();
}
}  // namespace

const char* motion_source_name(MotionSource s) {
    switch (s) {
        case MotionSource::unknown: return "unknown";
        case MotionSource::span: return "span";
        case MotionSource::topic: return "topic";
    }
    return "unknown";
}

std::vector<std::string> load_columns() { return columns(kLoadChannels, 3); }
std::vector<std::string> motion_columns() { return columns(kMotionChannels, 2); }
std::vector<std::string> gust_columns() { return columns(kGustChannels, 2); }

MonitorState::MonitorState(SpanLayout layout, double lease, double frame_rate, int nodes_every)
    : layout_(std::move(layout)), frame_rate_(frame_rate), nodes_every_(std::max(1, nodes_every)), nodes_(lease) {
    for (const auto& s : layout_.sections) {
        Section sec;
        sec.layout = s;
        sections_.push_back(std::move(sec));
        nodes_.expect(windloads_NODE_SECTION, s.id);
    }
    nodes_.expect(windloads_NODE_MOTION, -1);
    if (layout_.gust) nodes_.expect(windloads_NODE_GUST, -1);
    if (!layout_.sections.empty()) reference_section_ = layout_.sections.front().id;
}

MonitorState::Section* MonitorState::section(int id) {
    for (auto& s : sections_) {
        if (s.layout.id == id) return &s;
    }
    return nullptr;
}

void MonitorState::load(const windloads_Load& l) {
    Section* s = section(l.section_id);
    if (!s) return;
    // Only a step's committed load is plotted (an explicit step's or a commit's), as the
    // recorder keeps them; trials and rollback acknowledgements are not the step's load.
    if (l.iteration > 0 || l.iteration == windloads_MOTION_ROLLBACK) {
        if (l.iteration > 0) ++s->trials;
        return;
    }
    ++s->loads_seen;
    ++loads_seen_;
    s->status_seen |= l.status;
    if (l.status & windloads_LOAD_INVALID_MASK) {
        ++s->invalid;
        return;
    }
    const double v[13] = {l.lift, l.moment, l.drag,
                          l.lift_quasi_static, l.lift_self_excited, l.lift_buffeting,
                          l.moment_quasi_static, l.moment_self_excited, l.moment_buffeting,
                          l.drag_quasi_static, l.drag_self_excited, l.drag_buffeting,
                          l.effective_angle};
    s->loads.add(l.time, l.step, v);
    // The span's forced motion of this step, as the time master sent it (see MotionSource).
    double m[4];
    if (motion_source_ == MotionSource::span && l.section_id != reference_section_ && model_(l.section_id, l.time, m)) {
        s->motion.add(l.time, l.step, m);
    }
    s->last_step = std::max<long long>(s->last_step, l.step);
    if (first_step_ < 0 || l.step < first_step_) first_step_ = l.step;
    last_step_ = std::max<long long>(last_step_, l.step);
}

void MonitorState::motion(const windloads_Motion& m) {
    if (m.section_id == reference_section_) {
        iterations_.motion(m.step, m.iteration);
        if (motion_source_ != MotionSource::topic) {
            const double got[4] = {m.h, m.alpha, m.hdot, m.alphadot};
            double want[4];
            bool finite = std::isfinite(m.time);
            for (double v : got) finite = finite && std::isfinite(v);
            if (m.iteration != windloads_MOTION_EXPLICIT || !model_) {
                motion_source_ = MotionSource::topic;  // a solver's trials and commits, or no model
            } else if (finite) {  // (a non-finite sample is a fault, not another motion)
                bool same = model_(m.section_id, m.time, want);
                for (int i = 0; i < 4 && same; ++i) same = std::abs(got[i] - want[i]) <= 1e-12 * std::max(1.0, std::abs(want[i]));
                motion_source_ = same ? MotionSource::span : MotionSource::topic;
            }
        }
    }
    Section* s = section(m.section_id);
    if (!s) return;
    // While the other sections' motion is computed, their samples (a plain writer's) would be
    // the same points twice.
    if (m.section_id != reference_section_ && motion_source_ != MotionSource::topic) return;
    ++s->motions_seen;
    // A trial's motion is the step's once the step is committed (a commit carries no motion).
    if (m.iteration > 0) {
        s->trial = m;
        return;
    }
    if (m.iteration == windloads_MOTION_ROLLBACK) {
        s->trial.reset();
        return;
    }
    const windloads_Motion* committed = &m;
    if (m.iteration == windloads_MOTION_COMMIT) {
        if (!s->trial || s->trial->step != m.step) return;
        committed = &*s->trial;
    }
    const double v[4] = {committed->h, committed->alpha, committed->hdot, committed->alphadot};
    s->motion.add(committed->time, committed->step, v);
    if (m.iteration == windloads_MOTION_COMMIT) s->trial.reset();
}

void MonitorState::gust(const windloads_Gust& g) {
    Section* s = section(g.section_id);
    if (!s) return;
    ++s->gusts_seen;
    const double v[2] = {g.u, g.w};
    s->gust.add(g.time, 0, v);
}

void MonitorState::heartbeat(const windloads_Heartbeat& b, double now) { nodes_.heard(b, now); }

void MonitorState::timing(const windloads_Timing& t, double now) {
    timing_ = t;
    timing_at_ = now;
}

std::string MonitorState::layout_json() const {
    JsonWriter j;
    j.begin_object();
    j.key("span").string(layout_.name);
    j.key("domain").integer(layout_.domain);
    j.key("time_step").number(layout_.time_step);
    j.key("steps").integer(layout_.steps);
    j.key("gust").boolean(layout_.gust);
    j.key("pacing").string(layout_.pacing);
    j.key("rate_hz").number(layout_.rate_hz);
    j.key("lease_s").number(nodes_.lease());
    j.key("frame_rate").number(frame_rate_);
    j.key("sections").begin_array();
    for (const auto& s : layout_.sections) {
        j.begin_object();
        j.key("id").integer(s.id);
        j.key("y").number(s.y);
        j.key("deck").string(s.deck);
        j.key("width").number(s.width);
        j.key("influence_length").number(s.influence_length);
        j.key("wind_speed").number(s.wind_speed);
        j.key("static_angle").number(s.static_angle);
        j.end_object();
    }
    j.end_array();
    j.key("load_columns");
    write_strings(j, load_columns());
    j.key("motion_columns");
    write_strings(j, motion_columns());
    j.key("gust_columns");
    write_strings(j, gust_columns());
    j.end_object();
    return j.take();
}

double MonitorState::steps_per_second(double now) {
    step_history_.emplace_back(now, last_step_);
    while (step_history_.size() > 2 && now - step_history_[1].first >= 2.0) step_history_.pop_front();
    const auto& [t0, s0] = step_history_.front();
    if (now - t0 < 0.5 || s0 < 0) return std::nan("");
    return static_cast<double>(last_step_ - s0) / (now - t0);
}

void MonitorState::write_nodes(JsonWriter& j, double now) {
    nodes_.update(now);
    j.begin_array();
    for (const auto& r : nodes_.rows()) {
        j.begin_object();
        j.key("kind").string(kind_name(r.kind));
        j.key("id").integer(r.id);
        j.key("status").string(status_name(r.status));
        if (r.heard) {
            const auto& b = r.last;
            j.key("state").string(state_name(b.state));
            j.key("last_step").integer(b.last_step);
            j.key("silent_s").number(now - r.last_heard);
            j.key("beats").integer(r.beats);
            j.key("times_lost").integer(r.times_lost);
            j.key("received").integer(b.samples_received);
            j.key("published").integer(b.samples_published);
            j.key("duplicate").integer(b.rejected_duplicate);
            j.key("out_of_order").integer(b.rejected_out_of_order);
            j.key("non_finite").integer(b.non_finite_inputs);
            j.key("gaps").integer(b.step_gaps);
            j.key("unknown_section").integer(b.unknown_section);
            j.key("late_loads").integer(b.late_loads);
            j.key("missed_ticks").integer(b.missed_ticks);
        }
        j.end_object();
    }
    j.end_array();
}

void MonitorState::write_timing(JsonWriter& j, double now) const {
    if (!timing_) {
        j.null();
        return;
    }
    const auto& t = *timing_;
    j.begin_object();
    j.key("pacing").string(t.pacing == windloads_PACING_FIXED_RATE ? "fixed_rate" : "lock_step");
    j.key("rate_hz").number(t.rate_hz);
    j.key("age_s").number(now - timing_at_);
    j.key("steps").integer(t.steps);
    j.key("latencies").integer(t.latencies);
    j.key("on_time").integer(t.loads_on_time);
    j.key("late_loads").integer(t.late_loads);
    j.key("missed_ticks").integer(t.missed_ticks);
    j.key("p50_us").number(1e6 * t.p50);
    j.key("p90_us").number(1e6 * t.p90);
    j.key("p99_us").number(1e6 * t.p99);
    j.key("p999_us").number(1e6 * t.p999);
    j.key("max_us").number(1e6 * t.max);
    // Bin 0 below 1 us, bin k [10^((k-1)/10), 10^(k/10)) us, the last above 10 s.
    j.key("counts").begin_array();
    for (int k = 0; k < windloads_TIMING_BINS; ++k) j.integer(static_cast<long long>(t.latency_counts[k]));
    j.end_array();
    j.end_object();
}

void MonitorState::write_iterations(JsonWriter& j) const {
    const auto& it = iterations_;
    j.begin_object();
    j.key("section").integer(reference_section_);
    j.key("steps").integer(it.steps());
    j.key("last_step").integer(it.last_step());
    j.key("last_iterations").integer(it.last_iterations());
    j.key("mean_iterations").number(it.mean_iterations());
    j.key("max_iterations").integer(it.max_iterations());
    j.key("trials").integer(it.trials());
    j.key("rollbacks").integer(it.rollbacks());
    j.key("counts").begin_array();
    for (long long c : it.counts()) j.integer(c);
    j.end_array();
    j.end_object();
}

// Flushes every section's `decimator` into the array `key`: a point for each section that had samples.
void MonitorState::write_points(JsonWriter& j, const char* key, Decimator Section::*decimator) {
    j.key(key).begin_array();
    for (auto& s : sections_) {
        if (auto p = (s.*decimator).flush()) write_point(j, s.layout.id, *p);
    }
    j.end_array();
}

void MonitorState::write_status(JsonWriter& j, double now) {
    j.key("last_step").integer(last_step_);
    j.key("motion_source").string(motion_source_name(motion_source_));
    j.key("sections").begin_array();
    for (const auto& s : sections_) {
        j.begin_object();
        j.key("id").integer(s.layout.id);
        j.key("loads").integer(s.loads_seen);
        j.key("invalid").integer(s.invalid);
        j.key("trials").integer(s.trials);
        j.key("motions").integer(s.motions_seen);
        j.key("gusts").integer(s.gusts_seen);
        j.key("last_step").integer(s.last_step);
        j.key("status_seen").integer(s.status_seen);
        j.end_object();
    }
    j.end_array();
    j.key("nodes");
    write_nodes(j, now);
    j.key("timing");
    write_timing(j, now);
    j.key("iterations");
    write_iterations(j);
}

std::string MonitorState::frame(double now) {
    JsonWriter j;
    j.begin_object();
    j.key("frame").integer(++frames_);
    write_points(j, "loads", &Section::loads);
    write_points(j, "motion", &Section::motion);
    write_points(j, "gust", &Section::gust);
    if (frames_ == 1 || frames_ % nodes_every_ == 0) {
        j.key("steps_per_s").number(steps_per_second(now));
        write_status(j, now);
    }
    j.end_object();
    return j.take();
}

std::string MonitorState::state_json(double now) {
    JsonWriter j;
    j.begin_object();
    j.key("span").string(layout_.name);
    j.key("frames").integer(frames_);
    j.key("loads_seen").integer(loads_seen_);
    j.key("steps_seen").integer(steps_seen());
    write_status(j, now);
    j.end_object();
    return j.take();
}

}  // namespace windloads::monitor
