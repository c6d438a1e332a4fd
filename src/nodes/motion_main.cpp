// windloads-motion: forced motion for every section of a span (see --help).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <thread>

#include <unistd.h>

#include "nodes/node_support.hpp"

using namespace windloads;

namespace {

const char* kUsage = R"(Usage: windloads-motion --span FILE [options]

The time master of a span: publishes the forced motion of every section (harmonic rotation or
heave with a smooth start and a spanwise phase lag, or a CSV time history, as the span's 'motion'
block says) on the Motion topic, step by step, and collects the sections' loads.

Pacing:
  lock_step   step n+1 goes out only when every section's valid load for step n has arrived;
              a section silent for longer than the span's motion.timeout_s ends the run with a
              message naming it (exit 3).
  fixed_rate  real time: one step every 1/rate_hz seconds of wall clock, never waiting for a
              section; a load that comes after the next tick is late, a tick not answered by
              every section before the next one is missed. Counted in the heartbeat; a summary
              with the latency histogram is printed (and written with --latency-report) at exit.
              No allocation, logging or file I/O between the ticks.

Before the first step it waits (up to max(timeout, 5 s)) for every section's heartbeat, and for
the recorder's with --wait-recorder, and names the ones that never appeared.

Options:
  --span FILE            span configuration (config/spans/*.yaml)
  --steps N              number of steps (default: the span's 'steps')
  --pacing MODE          lock_step or fixed_rate (default: the span's)
  --rate HZ              fixed_rate step rate (default: the span's motion.rate_hz)
  --wait-recorder        wait for a recorder before starting
  --wait-for-restart     lock-step: when a section loses its heartbeat, keep waiting (up to the
                         timeout) for it to come back instead of stopping at once
  --inject-nan STEP      fault test: at STEP, send every section a NaN sample before the real one
  --latency-csv FILE     write the round trip of every step [s] to FILE
  --latency-report FILE  fixed rate: write the summary (counts, p50, p90, p99, p99.9, max) to FILE
  --rt-priority N        SCHED_FIFO at priority N when permitted
  --cpu N                pin to CPU N when permitted
  --mlock                lock all memory when permitted
  --domain N             DDS domain id (default: the span's dds.domain_id)
  --dds-config FILE      Cyclone DDS XML (default: $CYCLONEDDS_URI, else config/dds/loopback.xml)
  --quiet                no progress lines
  --list-sections        print the span's section ids, one per line, and exit
  --gust-source          print the span's gust source (none or dds) and exit
  --help                 this text

Prints a summary at the end; its last line is machine-readable:
  summary steps=N sections=S seconds=T steps_per_s=R rtt_p50_us=.. rtt_p90_us=.. rtt_p99_us=.. rtt_max_us=..
Exit status: 0 done, 1 DDS failure, 2 bad option or config, 3 a section or the recorder did not answer.
)";

int run(int argc, char** argv) {
    dds::ShutdownSignal signal;
    const nodes::Args args(argc, argv, kUsage,
                           {"--span", "--steps", "--pacing", "--rate", "--inject-nan", "--latency-csv", "--latency-report", "--domain",
                            "--dds-config", "--rt-priority", "--cpu"},
                           {"--wait-recorder", "--quiet", "--list-sections", "--gust-source", "--mlock", "--wait-for-restart"});
    const auto span = nodes::load_span(args);
    if (args.has("--gust-source")) {
        std::printf("%s\n", span.gust_from_dds ? "dds" : "none");
        return nodes::kExitOk;
    }
    if (args.has("--list-sections")) {
        for (const auto& s : span.sections) std::printf("%d\n", s.id);
        return nodes::kExitOk;
    }
    const long steps = args.integer("--steps", span.steps);
    if (steps < 1) throw nodes::UsageError("--steps: expected >= 1");
    config::Pacing pacing = span.motion.pacing;
    if (args.has("--pacing")) {
        const auto p = args.value("--pacing");
        if (p == "lock_step") pacing = config::Pacing::lock_step;
        else if (p == "fixed_rate") pacing = config::Pacing::fixed_rate;
        else throw nodes::UsageError("--pacing: expected lock_step or fixed_rate");
    }
    const double rate = args.number("--rate", span.motion.rate_hz);
    if (!(rate > 0.0)) throw nodes::UsageError("--rate: expected > 0");
    const long inject_at = args.integer("--inject-nan", -1);
    const bool quiet = args.has("--quiet");

    nodes::configure_realtime("windloads-motion", static_cast<int>(args.integer("--rt-priority", 0)),
                              static_cast<int>(args.integer("--cpu", -1)), args.has("--mlock"));
    nodes::NodeContext node(span, nodes::domain_of(args, span), signal);
    std::vector<int> ids;
    for (const auto& sec : span.sections) ids.push_back(sec.id);
    const dds::SectionWriters<windloads_Motion> motion_writer(node.participant, node.motion(), ids);
    const dds::Reader<windloads_Load> load_reader(node.participant, node.load());
    const dds::ReadCondition load_ready(load_reader);
    node.waitset.attach(load_ready, 2);
    const auto& waitset = node.waitset;
    const auto& hb_writer = node.heartbeat_writer;
    const auto& hb_reader = node.heartbeat_reader;

    const std::size_t n_sections = span.sections.size();
    auto hb = nodes::heartbeat(windloads_NODE_MOTION, -1, windloads_NODE_STARTING);
    hb_writer.write(hb);

    // Discovery: every section (and the recorder) alive and matched.
    std::set<int> alive;
    bool recorder_alive = !args.has("--wait-recorder");
    bool gust_alive = !span.gust_from_dds;
    std::vector<windloads_Heartbeat> beats;
    // Last heartbeat of every section: a section silent for longer than the heartbeat lease (3 s,
    // a heartbeat a second) is lost - killed, stopped or cut off.
    std::map<int, double> last_beat;
    constexpr double kHeartbeatLease = 3.0;
    auto read_beats = [&] {
        beats.clear();
        hb_reader.take(beats);
        const double now = nodes::now_seconds();
        for (const auto& b : beats) {
            if (b.node_kind == windloads_NODE_SECTION) last_beat[b.section_id] = now;
            if (b.node_kind == windloads_NODE_SECTION && b.state == windloads_NODE_RUNNING) alive.insert(b.section_id);
            if (b.node_kind == windloads_NODE_RECORDER && b.state == windloads_NODE_RUNNING) recorder_alive = true;
            if (b.node_kind == windloads_NODE_GUST && b.state == windloads_NODE_RUNNING) gust_alive = true;
        }
    };
    auto missing_sections = [&](const std::set<int>& have) {
        std::string names;
        for (const auto& s : span.sections) {
            if (!have.count(s.id)) names += (names.empty() ? "" : ", ") + std::to_string(s.id);
        }
        return names;
    };
    const double discovery_timeout = std::max(span.motion.timeout, 5.0);
    const bool discovered = nodes::wait_until(waitset, signal, discovery_timeout, [&] {
        read_beats();
        return alive.size() >= n_sections && recorder_alive && gust_alive && motion_writer.unmatched() == 0 &&
               load_reader.matched_writers() >= n_sections;
    });
    if (signal.requested()) return nodes::kExitOk;
    if (!discovered) {
        const std::string silent = missing_sections(alive);
        std::string who = silent.empty() ? "" : "section(s) " + silent;
        for (const auto& [ok, name] : {std::pair<bool, const char*>{recorder_alive, "the recorder"}, {gust_alive, "the gust generator"}}) {
            if (!ok) who += (who.empty() ? "" : " and ") + std::string(name);
        }
        std::fprintf(stderr, "windloads-motion: no answer after %.0f s from %s\n", discovery_timeout, who.c_str());
        return nodes::kExitPeerTimeout;
    }

    hb.state = windloads_NODE_RUNNING;
    hb_writer.write(hb);
    std::vector<double> round_trips;
    round_trips.reserve(static_cast<std::size_t>(steps));
    std::vector<windloads_Load> loads;
    std::set<int> answered;
    long long invalid_loads = 0, late_or_missing = 0, received = 0;
    const double start = nodes::now_seconds();
    double next_progress = start + 1.0;
    const double period = 1.0 / rate;
    long n = 0;

    auto publish_step = [&](long step) {
        const double t = static_cast<double>(step) * span.time_step;
        for (const auto& s : span.sections) {
            const auto m = config::section_motion(span, s, t);
            windloads_Motion sample{s.id, step, 0, t, m.h, m.hdot, m.alpha, m.alphadot};
            if (step == inject_at) {
                windloads_Motion bad = sample;
                bad.alpha = std::numeric_limits<double>::quiet_NaN();
                motion_writer.write(bad);
            }
            motion_writer.write(sample);
        }
        hb.last_step = step;
        hb.samples_published += static_cast<long long>(n_sections);
    };
    auto collect = [&](long step) {
        read_beats();  // keeps the heartbeat read condition from firing again and again
        loads.clear();
        load_reader.take(loads);
        for (const auto& l : loads) {
            ++received;
            if (l.status & windloads_LOAD_INVALID_MASK) {
                ++invalid_loads;
                continue;
            }
            if (l.step == step) answered.insert(l.section_id);
        }
        return answered.size() >= n_sections;
    };

    // Fixed rate: per tick the send time, the answers so far and, once complete, the latency;
    // allocated before the first tick.
    struct Ticks {
        std::vector<double> sent, latency;
        std::vector<std::size_t> answered;
        long long on_time = 0, late = 0;
    } ticks;
    if (pacing == config::Pacing::fixed_rate) {
        ticks.sent.assign(static_cast<std::size_t>(steps), 0.0);
        ticks.latency.assign(static_cast<std::size_t>(steps), std::nan(""));
        ticks.answered.assign(static_cast<std::size_t>(steps), 0);
        loads.reserve(64 * n_sections);
    }
    auto take_timed_loads = [&](long current) {
        read_beats();
        loads.clear();
        load_reader.take(loads);
        const double now = nodes::now_seconds();
        for (const auto& l : loads) {
            ++received;
            if (l.status & windloads_LOAD_INVALID_MASK) {
                ++invalid_loads;
                continue;
            }
            if (l.step < 0 || l.step > current) continue;
            const auto k = static_cast<std::size_t>(l.step);
            if (l.step == current) ++ticks.on_time;  // before the next tick is due
            else ++ticks.late, ++hb.late_loads;
            if (++ticks.answered[k] == n_sections) ticks.latency[k] = now - ticks.sent[k];
        }
    };
    for (; n < steps && !signal.requested(); ++n) {
        if (pacing == config::Pacing::fixed_rate) {
            // Tick n: send at its due time, then take loads until the next tick is due.
            const double due = start + static_cast<double>(n) * period;
            const double wait = due - nodes::now_seconds();
            if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
            ticks.sent[static_cast<std::size_t>(n)] = nodes::now_seconds();
            publish_step(n);
            const double next_due = due + period;
            nodes::wait_until(waitset, signal, next_due - nodes::now_seconds(), [&] {
                take_timed_loads(n);
                return ticks.answered[static_cast<std::size_t>(n)] >= n_sections;
            });
            take_timed_loads(n);
            if (ticks.answered[static_cast<std::size_t>(n)] < n_sections) ++hb.missed_ticks;
        } else {
            answered.clear();
            const double sent = nodes::now_seconds();
            publish_step(n);
            // Wait for every load, unless a section that owes one has lost its heartbeat (then stop
            // at once, or with --wait-for-restart keep waiting up to the timeout for it to come back).
            std::string lost;
            const bool complete = nodes::wait_until(waitset, signal, span.motion.timeout, [&] {
                if (collect(n)) return true;
                if (args.has("--wait-for-restart")) return false;
                const double now = nodes::now_seconds();
                lost.clear();
                for (const auto& sec : span.sections) {
                    if (!answered.count(sec.id) && now - last_beat[sec.id] > kHeartbeatLease) {
                        lost += (lost.empty() ? "" : ", ") + std::to_string(sec.id);
                    }
                }
                return !lost.empty();
            });
            if (!complete || !lost.empty()) {
                if (signal.requested()) break;
                if (!lost.empty()) {
                    std::fprintf(stderr, "windloads-motion: step %ld: section(s) %s lost (no heartbeat for %.0f s); stopping\n", n,
                                 lost.c_str(), kHeartbeatLease);
                } else {
                    std::fprintf(stderr, "windloads-motion: step %ld: no load after %.1f s from section(s) %s\n", n,
                                 span.motion.timeout, missing_sections(answered).c_str());
                }
                hb.state = windloads_NODE_FAILED;
                hb.last_step = n - 1;  // the last step every section answered: a recorder keeps those
                hb_writer.write(hb);
                nodes::wait_until(waitset, signal, 0.3, [] { return false; });  // let the heartbeat go out
                return nodes::kExitPeerTimeout;
            }
            round_trips.push_back(nodes::now_seconds() - sent);
        }
        const double now = nodes::now_seconds();
        if (now >= next_progress) {
            hb_writer.write(hb);
            if (!quiet && pacing == config::Pacing::lock_step) {  // no logging between real-time ticks
                std::fprintf(stderr, "windloads-motion: step %ld/%ld (%.0f steps/s)%s", n + 1, steps,
                             static_cast<double>(n + 1) / (now - start), isatty(2) ? "\r" : "\n");
            }
            next_progress = now + 1.0;
        }
    }
    const double seconds = nodes::now_seconds() - start;
    if (pacing == config::Pacing::fixed_rate) {
        // Loads still on their way come late; what never comes within the timeout is missing.
        const long long expected = static_cast<long long>(n) * static_cast<long long>(n_sections);
        nodes::wait_until(waitset, signal, span.motion.timeout, [&] {
            take_timed_loads(n);
            return ticks.on_time + ticks.late >= expected;
        });
        late_or_missing = expected - ticks.on_time - ticks.late;
        for (long k = 0; k < n; ++k) {
            const double l = ticks.latency[static_cast<std::size_t>(k)];
            if (!std::isnan(l)) round_trips.push_back(l);
        }
    }
    hb.state = windloads_NODE_FINISHED;
    hb.last_step = n - 1;
    hb_writer.write(hb);
    if (!quiet && isatty(2)) std::fprintf(stderr, "\n");

    if (args.has("--latency-csv")) {
        std::ofstream out(args.value("--latency-csv"));
        out << "step,round_trip_s\n";
        out.precision(9);
        for (std::size_t i = 0; i < round_trips.size(); ++i) out << i << ',' << round_trips[i] << '\n';
    }
    std::printf("windloads-motion: %ld steps of %zu sections in %.2f s (%.0f steps/s), %s pacing\n", n, n_sections,
                seconds, static_cast<double>(n) / seconds, pacing == config::Pacing::lock_step ? "lock-step" : "fixed-rate");
    if (invalid_loads) std::printf("windloads-motion: %lld loads flagged invalid\n", invalid_loads);
    if (late_or_missing) std::printf("windloads-motion: %lld loads missing at the end\n", late_or_missing);
    if (pacing == config::Pacing::fixed_rate) {
        char report[512];
        std::snprintf(report, sizeof report,
                      "realtime rate_hz=%.1f ticks=%ld sections=%zu loads_sent=%lld on_time=%lld late=%lld missing=%lld "
                      "missed_ticks=%lld p50_us=%.1f p90_us=%.1f p99_us=%.1f p999_us=%.1f max_us=%.1f\n",
                      rate, n, n_sections, static_cast<long long>(n) * static_cast<long long>(n_sections), ticks.on_time,
                      ticks.late, late_or_missing, static_cast<long long>(hb.missed_ticks), 1e6 * nodes::percentile(round_trips, 50),
                      1e6 * nodes::percentile(round_trips, 90), 1e6 * nodes::percentile(round_trips, 99),
                      1e6 * nodes::percentile(round_trips, 99.9), 1e6 * nodes::percentile(round_trips, 100));
        std::fputs(report, stdout);
        if (args.has("--latency-report")) {
            std::ofstream out(args.value("--latency-report"));
            out << "# windloads-motion fixed-rate run: tick latency = time from sending a tick's motions to the last\n"
                << "# section's load; on_time = loads before the next tick, late = after, missing = never (within timeout)\n"
                << report;
        }
    }
    std::printf("summary steps=%ld sections=%zu seconds=%.3f steps_per_s=%.1f rtt_p50_us=%.1f rtt_p90_us=%.1f "
                "rtt_p99_us=%.1f rtt_max_us=%.1f cpu_s=%.3f\n",
                n, n_sections, seconds, static_cast<double>(n) / seconds, 1e6 * nodes::percentile(round_trips, 50),
                1e6 * nodes::percentile(round_trips, 90), 1e6 * nodes::percentile(round_trips, 99),
                1e6 * nodes::percentile(round_trips, 100), nodes::process_cpu_seconds());
    // Give the last heartbeat time to reach the others (reliable, but the process is about to go).
    nodes::wait_until(waitset, signal, 0.3, [] { return false; });
    return nodes::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
    return nodes::run_main("windloads-motion", [&] { return run(argc, argv); });
}
