// The monitor without DDS and without HTTP: decimation, the node table and its lease, the
// iterations per step, the frame ring, the JSON the page gets, the request routes, --listen.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "monitor/decimator.hpp"
#include "monitor/frame_ring.hpp"
#include "monitor/http_routes.hpp"
#include "monitor/iteration_stats.hpp"
#include "monitor/json.hpp"
#include "monitor/listen_address.hpp"
#include "monitor/monitor_state.hpp"
#include "monitor/node_table.hpp"

using namespace windloads::monitor;
using nlohmann::json;

namespace {

SpanLayout three_sections(bool gust = false) {
    SpanLayout l;
    l.name = "test";
    l.domain = 7;
    l.time_step = 0.01;
    l.steps = 100;
    l.gust = gust;
    l.pacing = "lock_step";
    for (int id = 1; id <= 3; ++id) {
        SectionLayout s;
        s.id = id;
        s.y = 60.0 * (id - 1);
        s.deck = "akashi";
        s.width = 35.5;
        s.influence_length = 50.0;
        s.wind_speed = 40.0;
        l.sections.push_back(s);
    }
    return l;
}

windloads_Load load(int section, long long step, double lift, int iteration = 0, std::uint32_t status = 0) {
    windloads_Load l{};
    l.section_id = section;
    l.step = step;
    l.iteration = iteration;
    l.time = 0.01 * static_cast<double>(step);
    l.lift = lift;
    l.moment = 2.0 * lift;
    l.drag = 100.0;
    l.lift_quasi_static = 0.5 * lift;
    l.lift_self_excited = 0.5 * lift;
    l.status = status;
    return l;
}

windloads_Heartbeat beat(int kind, int id, int state, long long last_step = 0) {
    windloads_Heartbeat b{};
    b.node_kind = kind;
    b.section_id = id;
    b.state = state;
    b.last_step = last_step;
    return b;
}

std::size_t column(const json& layout, const std::string& list, const std::string& name) {
    const auto& c = layout.at(list);
    for (std::size_t i = 0; i < c.size(); ++i) {
        if (c[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
}

const json* node(const json& nodes, const std::string& kind, int id) {
    for (const auto& n : nodes) {
        if (n.at("kind") == kind && n.at("id") == id) return &n;
    }
    return nullptr;
}

}  // namespace

TEST(MonitorDecimator, OnePointPerFlushWithTheLastValuesAndTheRangeBetween) {
    Decimator d(3, 2);
    EXPECT_FALSE(d.flush().has_value());
    for (int i = 0; i < 1000; ++i) {
        const double v[3] = {std::sin(0.01 * i), i == 500 ? std::nan("") : static_cast<double>(i), -1.0 * i};
        d.add(0.01 * i, i, v);
    }
    const auto p = d.flush();
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(p->samples, 1000u);
    EXPECT_EQ(p->step, 999);
    EXPECT_DOUBLE_EQ(p->time, 9.99);
    EXPECT_DOUBLE_EQ(p->last[0], std::sin(9.99));
    EXPECT_DOUBLE_EQ(p->last[2], -999.0);  // not ranged, but every channel's last value
    EXPECT_NEAR(p->max[0], 1.0, 1e-4);     // the peak near step 157 is kept
    EXPECT_NEAR(p->min[0], -1.0, 1e-4);
    EXPECT_DOUBLE_EQ(p->min[1], 0.0);      // the NaN is not in the range
    EXPECT_DOUBLE_EQ(p->max[1], 999.0);
    EXPECT_FALSE(d.flush().has_value()) << "a flush starts a new point";
    const double v[3] = {5.0, 6.0, 7.0};
    d.add(10.0, 1000, v);
    const auto q = d.flush();
    ASSERT_TRUE(q.has_value());
    EXPECT_EQ(q->samples, 1u);
    EXPECT_DOUBLE_EQ(q->min[0], 5.0);
    EXPECT_DOUBLE_EQ(q->max[0], 5.0);
}

TEST(MonitorState, AFrameHoldsOnePointPerSectionWhateverTheStepRate) {
    MonitorState state(three_sections(), 3.0, 30.0);
    const json layout = json::parse(state.layout_json());
    EXPECT_EQ(layout.at("sections").size(), 3u);
    EXPECT_EQ(layout.at("sections")[1].at("y"), 60.0);
    const auto lift = column(layout, "load_columns", "lift");
    const auto lift_min = column(layout, "load_columns", "lift_min");
    const auto lift_max = column(layout, "load_columns", "lift_max");
    const auto samples = column(layout, "load_columns", "samples");
    const auto step = column(layout, "load_columns", "step");
    // 20 000 steps between two frames (a fast lock-step span), then 1 step (a slow one).
    for (long long n = 0; n < 20000; ++n) {
        for (int id = 1; id <= 3; ++id) state.load(load(id, n, 1000.0 * id * std::sin(0.001 * static_cast<double>(n))));
    }
    json f = json::parse(state.frame(1.0));
    ASSERT_EQ(f.at("loads").size(), 3u);
    for (const auto& p : f.at("loads")) {
        const int id = p[0];
        EXPECT_EQ(p[samples], 20000);
        EXPECT_EQ(p[step], 19999);
        const double newest = 1000.0 * id * std::sin(19.999);
        EXPECT_NEAR(p[lift].get<double>(), newest, 5e-6 * std::abs(newest));  // 6 significant digits
        EXPECT_NEAR(p[lift_max].get<double>(), 1000.0 * id, 1e-2 * id);
        EXPECT_NEAR(p[lift_min].get<double>(), -1000.0 * id, 1e-2 * id);
    }
    state.load(load(2, 20000, 1.0));
    f = json::parse(state.frame(1.04));
    ASSERT_EQ(f.at("loads").size(), 1u) << "only the section that had a load";
    EXPECT_EQ(f.at("loads")[0][0], 2);
    EXPECT_EQ(f.at("loads")[0][samples], 1);
    f = json::parse(state.frame(1.08));
    EXPECT_TRUE(f.at("loads").empty());
}

TEST(MonitorState, TrialsAndInvalidLoadsAreNotPlottedButCounted) {
    MonitorState state(three_sections(), 3.0, 30.0);
    const json layout = json::parse(state.layout_json());
    const auto lift = column(layout, "load_columns", "lift");
    state.load(load(1, 0, 10.0, 1));   // a trial
    state.load(load(1, 0, 20.0, -1));  // the commit: the step's load
    state.load(load(1, 1, std::nan(""), 0, windloads_LOAD_NON_FINITE_INPUT));
    state.load(load(1, 2, 30.0, -2));  // a rollback's acknowledgement
    state.load(load(9, 0, 1.0));       // not a section of the span
    const json f = json::parse(state.frame(0.0));  // the first frame has the counts
    ASSERT_EQ(f.at("loads").size(), 1u);
    EXPECT_EQ(f.at("loads")[0][lift], 20.0);
    const json& counts = f.at("sections")[0];
    EXPECT_EQ(counts.at("id"), 1);
    EXPECT_EQ(counts.at("loads"), 2) << "committed loads";
    EXPECT_EQ(counts.at("invalid"), 1);
    EXPECT_EQ(counts.at("trials"), 1);
    EXPECT_EQ(counts.at("status_seen"), windloads_LOAD_NON_FINITE_INPUT);
    EXPECT_EQ(json::parse(state.state_json(0.0)).at("sections")[0], counts) << "/api/state: the same counts";
}

TEST(MonitorState, TheGustAtEachSectionIsPlottedWithItsRange) {
    MonitorState state(three_sections(true), 3.0, 30.0);
    const json layout = json::parse(state.layout_json());
    EXPECT_EQ(layout.at("gust"), true);
    const auto time = column(layout, "gust_columns", "time");
    const auto w = column(layout, "gust_columns", "w");
    const auto w_min = column(layout, "gust_columns", "w_min");
    const auto w_max = column(layout, "gust_columns", "w_max");
    const auto samples = column(layout, "gust_columns", "samples");
    for (int k = 0; k < 50; ++k) {  // the generator runs ahead: many samples between two frames
        windloads_Gust g{};
        g.section_id = 3;
        g.time = 0.01 * k;
        g.u = 1.0;
        g.w = k == 20 ? -4.0 : 0.1 * k;
        state.gust(g);
    }
    windloads_Gust unknown{};
    unknown.section_id = 9;  // not a section of the span: ignored
    state.gust(unknown);
    const json f = json::parse(state.frame(0.0));
    ASSERT_EQ(f.at("gust").size(), 1u);
    const json& p = f.at("gust")[0];
    EXPECT_EQ(p[0], 3);
    EXPECT_EQ(p[samples], 50);
    EXPECT_DOUBLE_EQ(p[time].get<double>(), 0.49);
    EXPECT_DOUBLE_EQ(p[w].get<double>(), 4.9);
    EXPECT_DOUBLE_EQ(p[w_min].get<double>(), -4.0) << "the dip between two points is kept";
    EXPECT_DOUBLE_EQ(p[w_max].get<double>(), 4.9);
    EXPECT_EQ(f.at("sections")[2].at("gusts"), 50);
}

TEST(MonitorState, ACommittedStepPlotsItsLastTrialsMotion) {
    MonitorState state(three_sections(), 3.0, 30.0);
    const json layout = json::parse(state.layout_json());
    const auto h = column(layout, "motion_columns", "h");
    const auto samples = column(layout, "motion_columns", "samples");
    windloads_Motion m{};
    m.section_id = 1;
    m.step = 4;
    m.iteration = 1;
    m.h = 0.1;
    state.motion(m);
    m.iteration = 2;
    m.h = 0.2;
    state.motion(m);
    json f = json::parse(state.frame(0.0));
    EXPECT_TRUE(f.at("motion").empty()) << "a trial is not yet the step's motion";
    m.iteration = -1;
    m.h = 0.0;  // a commit carries no motion
    state.motion(m);
    f = json::parse(state.frame(0.1));
    ASSERT_EQ(f.at("motion").size(), 1u);
    EXPECT_EQ(f.at("motion")[0][h], 0.2);
    EXPECT_EQ(f.at("motion")[0][samples], 1);
}

namespace {
// A forced motion of the kind the span config gives: alpha = 0.01 sin(t + id).
bool model(int id, double t, double out[4]) {
    if (id < 1 || id > 3) return false;
    out[0] = 0.0, out[1] = 0.01 * std::sin(t + id), out[2] = 0.0, out[3] = 0.01 * std::cos(t + id);
    return true;
}
windloads_Motion forced(int id, long long step, int iteration = 0) {
    windloads_Motion m{};
    m.section_id = id;
    m.step = step;
    m.iteration = iteration;
    m.time = 0.01 * static_cast<double>(step);
    double v[4];
    model(id, m.time, v);
    m.h = v[0], m.alpha = v[1], m.hdot = v[2], m.alphadot = v[3];
    return m;
}
}  // namespace

TEST(MonitorState, TheSpansForcedMotionIsComputedWhileTheReferenceSectionsSamplesMatchIt) {
    MonitorState state(three_sections(), 3.0, 30.0);
    state.set_motion_model(model);
    const json layout = json::parse(state.layout_json());
    const auto alpha = column(layout, "motion_columns", "alpha");
    const auto samples = column(layout, "motion_columns", "samples");
    EXPECT_EQ(state.reference_section(), 1);
    EXPECT_EQ(state.motion_source(), MotionSource::unknown);
    auto nan_sample = forced(1, 0);
    nan_sample.alpha = std::nan("");
    state.motion(nan_sample);  // a fault sample says nothing about whose motion it is
    EXPECT_EQ(state.motion_source(), MotionSource::unknown);
    for (long long n = 0; n < 10; ++n) {
        state.motion(forced(1, n));
        for (int id = 1; id <= 3; ++id) state.load(load(id, n, 1.0));
    }
    EXPECT_EQ(state.motion_source(), MotionSource::span);
    state.motion(forced(3, 9));  // another section's sample (a plain writer): not plotted twice
    json f = json::parse(state.frame(0.0));
    EXPECT_EQ(f.at("motion_source"), "span");
    ASSERT_EQ(f.at("motion").size(), 3u) << "every section's motion: the first's read, the others' computed";
    for (const auto& p : f.at("motion")) {
        const int id = p[0];
        EXPECT_EQ(p[samples], id == 1 ? 11 : 10) << id;  // section 1: its NaN sample too
        EXPECT_NEAR(p[alpha].get<double>(), 0.01 * std::sin(0.09 + id), 1e-8) << id;
    }
    // A sample that is not the span's motion: the topic from now on, nothing computed.
    auto other = forced(1, 10);
    other.alpha += 1e-6;
    state.motion(other);
    EXPECT_EQ(state.motion_source(), MotionSource::topic);
    state.motion(forced(1, 11));
    EXPECT_EQ(state.motion_source(), MotionSource::topic) << "for good";
    for (int id = 1; id <= 3; ++id) state.load(load(id, 10, 1.0));
    state.motion(forced(2, 10));
    f = json::parse(state.frame(0.1));
    ASSERT_EQ(f.at("motion").size(), 2u) << "sections 1 and 2 from their samples, 3 has none";
    EXPECT_EQ(f.at("motion")[1][0], 2);
    EXPECT_EQ(f.at("motion")[1][samples], 1);
}

TEST(MonitorState, AStructuralSolversTrialsMakeTheMotionTheTopics) {
    MonitorState state(three_sections(), 3.0, 30.0);
    state.set_motion_model(model);
    state.motion(forced(1, 0, 1));
    EXPECT_EQ(state.motion_source(), MotionSource::topic);
    MonitorState no_model(three_sections(), 3.0, 30.0);
    no_model.motion(forced(1, 0));
    EXPECT_EQ(no_model.motion_source(), MotionSource::topic);
}

TEST(MonitorNodeTable, LostAfterTheLeaseAliveWhenItBeatsAgain) {
    NodeTable t(3.0);
    t.expect(windloads_NODE_SECTION, 2);
    t.expect(windloads_NODE_MOTION, -1);
    ASSERT_EQ(t.rows().size(), 2u);
    EXPECT_EQ(t.rows()[0].status, NodeStatus::unheard);
    t.heard(beat(windloads_NODE_MOTION, -1, windloads_NODE_RUNNING), 10.0);
    t.heard(beat(windloads_NODE_SECTION, 2, windloads_NODE_RUNNING, 40), 10.0);
    t.heard(beat(windloads_NODE_SECTION, 1, windloads_NODE_STARTING), 10.5);  // not expected: listed when heard
    ASSERT_EQ(t.rows().size(), 3u);
    EXPECT_EQ(t.rows()[0].id, 1) << "sections first, by id";
    EXPECT_EQ(t.rows()[2].kind, windloads_NODE_MOTION);
    t.update(12.9);
    for (const auto& r : t.rows()) EXPECT_EQ(r.status, NodeStatus::alive);
    t.heard(beat(windloads_NODE_MOTION, -1, windloads_NODE_RUNNING), 12.9);
    t.heard(beat(windloads_NODE_SECTION, 1, windloads_NODE_RUNNING), 12.9);
    t.update(13.1);  // section 2 silent for 3.1 s
    EXPECT_EQ(t.rows()[1].status, NodeStatus::lost);
    EXPECT_EQ(t.rows()[1].times_lost, 1);
    EXPECT_EQ(t.rows()[0].status, NodeStatus::alive);
    t.update(14.0);
    EXPECT_EQ(t.rows()[1].times_lost, 1) << "one loss, counted once";
    t.heard(beat(windloads_NODE_SECTION, 2, windloads_NODE_RUNNING, 41), 20.0);
    EXPECT_EQ(t.rows()[1].status, NodeStatus::alive);
    EXPECT_EQ(t.rows()[1].last.last_step, 41);
    EXPECT_EQ(t.rows()[1].beats, 2);
    // A node that finished, then went quiet, is finished, not lost; one that failed, failed.
    t.heard(beat(windloads_NODE_MOTION, -1, windloads_NODE_FINISHED, 99), 21.0);
    t.heard(beat(windloads_NODE_SECTION, 1, windloads_NODE_FAILED), 21.0);
    t.update(60.0);
    EXPECT_EQ(t.rows()[2].status, NodeStatus::finished);
    EXPECT_EQ(t.rows()[0].status, NodeStatus::failed);
    EXPECT_EQ(t.rows()[1].status, NodeStatus::lost);
}

TEST(MonitorNodeTable, EachChangeOfStatusIsReportedOnce) {
    NodeTable t(3.0);
    t.expect(windloads_NODE_SECTION, 1);
    EXPECT_TRUE(t.take_changes().empty()) << "expected, not heard: nothing to say";
    t.heard(beat(windloads_NODE_SECTION, 1, windloads_NODE_RUNNING, 5), 1.0);
    auto c = t.take_changes();
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].kind, windloads_NODE_SECTION);
    EXPECT_EQ(c[0].id, 1);
    EXPECT_EQ(c[0].status, NodeStatus::alive);
    EXPECT_EQ(c[0].last_step, 5);
    t.heard(beat(windloads_NODE_SECTION, 1, windloads_NODE_RUNNING, 6), 2.0);
    EXPECT_TRUE(t.take_changes().empty()) << "still alive";
    t.update(5.5);
    c = t.take_changes();
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].status, NodeStatus::lost);
    EXPECT_EQ(c[0].last_step, 6);
    t.update(6.0);
    t.heard(beat(windloads_NODE_MOTION, -1, windloads_NODE_FINISHED, 9), 6.0);
    t.heard(beat(windloads_NODE_SECTION, 1, windloads_NODE_RUNNING, 7), 6.0);
    c = t.take_changes();
    ASSERT_EQ(c.size(), 2u) << "the section back, the motion source heard finished";
    EXPECT_EQ(c[0].status, NodeStatus::alive);
    EXPECT_EQ(c[1].kind, windloads_NODE_MOTION);
    EXPECT_EQ(c[1].status, NodeStatus::finished);
    t.update(20.0);
    t.heard(beat(windloads_NODE_SECTION, 1, windloads_NODE_RUNNING, 8), 20.0);
    EXPECT_TRUE(t.take_changes().empty()) << "lost and back between two calls: no change to report";
}

TEST(MonitorState, NodesGoToThePageWithTheirStatusAndCounters) {
    MonitorState state(three_sections(true), 3.0, 30.0, 5);
    json f = json::parse(state.frame(0.0));
    ASSERT_TRUE(f.contains("nodes"));
    EXPECT_EQ(f.at("nodes").size(), 5u) << "3 sections, the time master, the gust generator: expected before heard";
    EXPECT_EQ(node(f.at("nodes"), "gust", -1)->at("status"), "unheard");
    auto b = beat(windloads_NODE_SECTION, 3, windloads_NODE_RUNNING, 77);
    b.samples_received = 78;
    b.rejected_duplicate = 2;
    state.heartbeat(b, 1.0);
    state.heartbeat(beat(windloads_NODE_RECORDER, -1, windloads_NODE_RUNNING, 70), 1.0);
    for (int i = 1; i < 4; ++i) EXPECT_FALSE(json::parse(state.frame(1.0 + i / 30.0)).contains("nodes")) << "every 5th frame";
    f = json::parse(state.frame(1.2));
    const json* s3 = node(f.at("nodes"), "section", 3);
    ASSERT_NE(s3, nullptr);
    EXPECT_EQ(s3->at("status"), "alive");
    EXPECT_EQ(s3->at("state"), "running");
    EXPECT_EQ(s3->at("last_step"), 77);
    EXPECT_EQ(s3->at("received"), 78);
    EXPECT_EQ(s3->at("duplicate"), 2);
    EXPECT_EQ(node(f.at("nodes"), "recorder", -1)->at("status"), "alive");
    EXPECT_EQ(f.at("nodes").size(), 6u);
    const json s = json::parse(state.state_json(4.5));
    EXPECT_EQ(node(s.at("nodes"), "section", 3)->at("status"), "lost");
    EXPECT_TRUE(s.at("timing").is_null()) << "no Timing sample yet";
}

TEST(MonitorState, TimingAndIterationsGoToThePage) {
    MonitorState state(three_sections(), 3.0, 30.0);
    windloads_Timing t{};
    t.pacing = windloads_PACING_FIXED_RATE;
    t.rate_hz = 1000.0;
    t.steps = 5000;
    t.latencies = 4990;
    t.late_loads = 12;
    t.missed_ticks = 3;
    t.p50 = 150e-6;
    t.p99 = std::numeric_limits<double>::quiet_NaN();
    t.latency_counts[22] = 4990;
    state.timing(t, 2.0);
    windloads_Motion m{};
    m.section_id = 1;
    for (long long step = 0; step < 3; ++step) {
        m.step = step;
        for (int i = 1; i <= 3 + static_cast<int>(step); ++i) {
            m.iteration = i;
            state.motion(m);
        }
        m.iteration = -1;
        state.motion(m);
    }
    const json s = json::parse(state.state_json(2.5));
    const json& timing = s.at("timing");
    EXPECT_EQ(timing.at("pacing"), "fixed_rate");
    EXPECT_EQ(timing.at("late_loads"), 12);
    EXPECT_EQ(timing.at("missed_ticks"), 3);
    EXPECT_DOUBLE_EQ(timing.at("p50_us").get<double>(), 150.0);
    EXPECT_TRUE(timing.at("p99_us").is_null()) << "NaN is null in JSON";
    EXPECT_EQ(timing.at("counts").size(), 72u);
    EXPECT_EQ(timing.at("counts")[22], 4990);
    EXPECT_DOUBLE_EQ(timing.at("age_s").get<double>(), 0.5);
    const json& it = s.at("iterations");
    EXPECT_EQ(it.at("steps"), 3);
    EXPECT_EQ(it.at("last_iterations"), 5);
    EXPECT_EQ(it.at("max_iterations"), 5);
    EXPECT_DOUBLE_EQ(it.at("mean_iterations").get<double>(), 4.0);
    EXPECT_EQ(it.at("counts"), json::parse("[0,0,1,1,1,0,0,0,0,0]"));
}

TEST(MonitorIterationStats, ExplicitStepsTrialsCommitsAndRollbacks) {
    IterationStats s;
    s.motion(0, 0);
    s.motion(1, 0);
    EXPECT_EQ(s.steps(), 2);
    EXPECT_EQ(s.last_iterations(), 1);
    EXPECT_EQ(s.trials(), 0);
    for (int i = 1; i <= 12; ++i) s.motion(2, i);
    s.motion(2, -1);
    EXPECT_EQ(s.steps(), 3);
    EXPECT_EQ(s.last_step(), 2);
    EXPECT_EQ(s.last_iterations(), 12);
    EXPECT_EQ(s.counts()[9], 1) << "10 or more";
    s.motion(3, 1);
    s.motion(3, 2);
    s.motion(2, -2);  // back to the state after step 2: step 3's trials are dropped
    s.motion(3, 1);
    s.motion(3, -1);
    EXPECT_EQ(s.rollbacks(), 1);
    EXPECT_EQ(s.last_iterations(), 1);
    EXPECT_EQ(s.steps(), 4);
    EXPECT_EQ(s.trials(), 15);
    EXPECT_DOUBLE_EQ(s.mean_iterations(), 15.0 / 4.0);
}

TEST(MonitorFrameRing, ANewClientGetsTheHistoryThenEachNewFrame) {
    FrameRing ring(3);
    for (const char* f : {"a", "b", "c", "d"}) ring.publish(f);
    std::uint64_t next = 0;
    auto got = ring.wait_after(0, std::chrono::milliseconds(0), next);
    ASSERT_EQ(got.size(), 3u) << "the ring holds the newest 3";
    EXPECT_EQ(*got[0], "b");
    EXPECT_EQ(*got[2], "d");
    EXPECT_EQ(next, 4u);
    got = ring.wait_after(next, std::chrono::milliseconds(10), next);
    EXPECT_TRUE(got.empty()) << "nothing new: the wait times out";
    std::thread producer([&] { ring.publish("e"); });
    got = ring.wait_after(next, std::chrono::milliseconds(5000), next);
    producer.join();
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(*got[0], "e");
    // A waiter is released at once when the ring stops.
    std::atomic<bool> returned{false};
    std::thread waiter([&] {
        std::uint64_t n = 0;
        ring.wait_after(5, std::chrono::milliseconds(60000), n);
        returned = true;
    });
    ring.stop();
    waiter.join();
    EXPECT_TRUE(returned);
    EXPECT_TRUE(ring.wait_after(0, std::chrono::milliseconds(0), next).empty()) << "stopped: nothing more";
}

TEST(MonitorJson, NumbersStringsAndNesting) {
    JsonWriter j;
    j.begin_object().key("a").number(1.5).key("nan").number(std::nan("")).key("s").string("q\"\\\n\x01");
    j.key("list").begin_array().integer(-3).boolean(true).null().begin_array().end_array().end_array().end_object();
    const json parsed = json::parse(j.str());
    EXPECT_EQ(parsed.at("a"), 1.5);
    EXPECT_TRUE(parsed.at("nan").is_null());
    EXPECT_EQ(parsed.at("s"), "q\"\\\n\x01");
    EXPECT_EQ(parsed.at("list"), json::parse("[-3, true, null, []]"));
}

TEST(MonitorRoutes, FilesJsonStreamNotFoundAndMethods) {
    const std::map<std::string, WebFile> files{{"index.html", {"text/html; charset=utf-8", "<html>"}},
                                               {"monitor.js", {"text/javascript; charset=utf-8", "js"}}};
    const Content content{&files, [] { return std::string("{\"layout\":1}"); }, [] { return std::string("{\"state\":1}"); }};
    auto r = route("GET", "/", content);
    EXPECT_EQ(r.status, 200);
    EXPECT_EQ(r.body, "<html>");
    EXPECT_EQ(r.content_type, "text/html; charset=utf-8");
    EXPECT_EQ(route("HEAD", "/monitor.js", content).body, "js");
    EXPECT_EQ(route("GET", "/api/state", content).body, "{\"state\":1}");
    EXPECT_EQ(route("GET", "/api/layout", content).content_type, "application/json");
    r = route("GET", "/stream", content);
    EXPECT_TRUE(r.stream);
    EXPECT_EQ(r.content_type, "text/event-stream");
    for (const char* path : {"", "index.html", "stream"}) EXPECT_EQ(route("GET", path, content).status, 400) << path;
    for (const char* path : {"/nope", "/index.html/", "/../index.html", "//monitor.js", "/api", "/stream/x"}) {
        r = route("GET", path, content);
        EXPECT_EQ(r.status, 404) << path;
        EXPECT_FALSE(r.stream) << path;
    }
    r = route("POST", "/", content);
    EXPECT_EQ(r.status, 405);
    EXPECT_EQ(r.allow, "GET, HEAD");
    EXPECT_EQ(route("DELETE", "/stream", content).status, 405);
    EXPECT_EQ(content_type_of("x.css"), "text/css; charset=utf-8");
    EXPECT_EQ(content_type_of("favicon.svg"), "image/svg+xml");
}

TEST(MonitorRoutes, ThePagesFilesAreShippedAndEachIsThere) {
    const auto files = load_web_files(std::string(WINDLOADS_SOURCE_DIR) + "/src/monitor/web");
    ASSERT_EQ(files.size(), 4u);
    EXPECT_NE(files.at("index.html").body.find("monitor.js"), std::string::npos);
    EXPECT_THROW(load_web_files("/nonexistent"), std::runtime_error);
}

TEST(MonitorListen, AddressesPortsAndLoopback) {
    auto a = parse_listen_address("127.0.0.1:8080");
    EXPECT_EQ(a.host, "127.0.0.1");
    EXPECT_EQ(a.port, 8080);
    EXPECT_TRUE(a.loopback);
    EXPECT_EQ(a.url(8080), "http://127.0.0.1:8080/");
    a = parse_listen_address("0.0.0.0:0");
    EXPECT_FALSE(a.loopback);
    EXPECT_EQ(a.port, 0);
    EXPECT_TRUE(parse_listen_address("127.3.2.1:1").loopback);
    EXPECT_TRUE(parse_listen_address("localhost:65535").loopback);
    EXPECT_FALSE(parse_listen_address("192.168.1.5:80").loopback);
    a = parse_listen_address("[::1]:9000");
    EXPECT_TRUE(a.ipv6);
    EXPECT_TRUE(a.loopback);
    EXPECT_EQ(a.host, "::1");
    EXPECT_EQ(a.url(9000), "http://[::1]:9000/");
    EXPECT_FALSE(parse_listen_address("[::]:9000").loopback);
    for (const char* bad : {"", "8080", "127.0.0.1", "127.0.0.1:", "127.0.0.1:65536", "127.0.0.1:80x", "127.0.0.1:-1",
                            "example.com:80", "300.1.1.1:80", "1.2.3:80", "[::1]", "[::1:80", "[nope]:80", ":80"}) {
        EXPECT_THROW(parse_listen_address(bad), BadListenAddress) << bad;
    }
    try {
        parse_listen_address("127.0.0.1:99999");
    } catch (const BadListenAddress& e) {
        EXPECT_NE(std::string(e.what()).find("PORT 0..65535"), std::string::npos) << e.what();
    }
}
