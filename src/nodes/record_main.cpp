// windloads-record: keeps every load of a span in one CSV per section (see --help).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "nodes/node_support.hpp"

using namespace windloads;
namespace fs = std::filesystem;

namespace {

const char* kUsage = R"(Usage: windloads-record --span FILE --out DIR [options]

Subscribes to the Load topic and writes one CSV per section, DIR/section_<id>.csv, with a header
giving units and the sign convention. Checks that no step is missing or duplicated and prints a
summary at the end. Only committed loads are recorded (explicit steps and commits; trials are
not); after a rollback the steps committed again are recorded again, not counted as duplicates.
Loads flagged invalid (non-finite input) are written too, with their status, but do not count
as the step's load. Ends when the motion source has finished and every step it
sent is recorded (or 5 s after it finished), or on SIGINT/SIGTERM.

Options:
  --span FILE         span configuration (config/spans/*.yaml)
  --out DIR           output folder (created)
  --sections LIST     comma-separated section ids to record (default: all of the span)
  --domain N          DDS domain id (default: the span's dds.domain_id)
  --dds-config FILE   Cyclone DDS XML (default: $CYCLONEDDS_URI, else config/dds/loopback.xml)
  --help              this text

Exit status: 0 complete, 1 DDS or I/O failure, 2 bad option or config, 4 steps missing or duplicated.
)";

const char* kHeader =
    "# windloads loads of one deck section, per unit span at the elastic centre.\n"
    "# Units: time s; drag, lift N/m; moment N m/m; influence_length m; effective_angle rad; compute_time s.\n"
    "# Signs (Scanlan): drag positive downwind, lift positive DOWN, moment positive NOSE-UP.\n"
    "# Nodal force = load * influence_length.  status bits: 1 angle outside validity, 2 non-finite input\n"
    "# (invalid), 4 time not increasing (invalid), 8 step not supported (invalid), 16 implausible input (invalid),\n"
    "# 256 step gap, 512 gust unavailable, 1024 rejected (invalid).\n"
    "step,iteration,time,drag,lift,moment,drag_quasi_static,lift_quasi_static,moment_quasi_static,"
    "drag_self_excited,lift_self_excited,moment_self_excited,drag_buffeting,lift_buffeting,moment_buffeting,"
    "influence_length,effective_angle,status,compute_time\n";

struct SectionRecord {
    std::ofstream file;
    long long next_step = 0;  // the step expected next
    long long rows = 0, valid = 0, invalid = 0, missing = 0, duplicate = 0;
};

int run(int argc, char** argv) {
    dds::ShutdownSignal signal;
    const nodes::Args args(argc, argv, kUsage, {"--span", "--out", "--sections", "--domain", "--dds-config"}, {});
    const auto span = nodes::load_span(args);
    const fs::path out = args.required("--out");
    fs::create_directories(out);

    std::map<int, SectionRecord> records;
    if (args.has("--sections")) {
        std::stringstream ss(args.value("--sections"));
        for (std::string item; std::getline(ss, item, ',');) {
            const int id = std::atoi(item.c_str());
            if (!span.section(id)) throw config::ConfigError(span.file + ": no section with id '" + item + "'");
            records[id];
        }
    } else {
        for (const auto& s : span.sections) records[s.id];
    }
    for (auto& [id, r] : records) {
        const auto path = out / ("section_" + std::to_string(id) + ".csv");
        r.file.open(path);
        if (!r.file) throw std::runtime_error("cannot write " + path.string());
        r.file << kHeader;
        r.file.precision(17);
    }

    nodes::NodeContext node(span, nodes::domain_of(args, span), signal);
    const dds::Reader<windloads_Load> load_reader(node.participant, node.load());
    const dds::ReadCondition load_ready(load_reader);
    node.waitset.attach(load_ready, 2);
    const auto& waitset = node.waitset;
    const auto& hb_writer = node.heartbeat_writer;
    const auto& hb_reader = node.heartbeat_reader;

    auto hb = nodes::heartbeat(windloads_NODE_RECORDER, -1, windloads_NODE_STARTING);
    nodes::MotionSourceWatch source;
    double next_heartbeat = 0.0;
    std::vector<windloads_Load> loads;

    auto complete = [&] {
        for (const auto& [id, r] : records) {
            if (r.next_step <= source.last_step()) return false;
        }
        return true;
    };
    while (!signal.requested()) {
        const double now = nodes::now_seconds();
        if (hb.state == windloads_NODE_STARTING && load_reader.matched_writers() >= records.size()) {
            hb.state = windloads_NODE_RUNNING;  // every recorded section's writer has matched: nothing will be lost
            next_heartbeat = 0.0;
        }
        if (now >= next_heartbeat) {
            hb_writer.write(hb);
            next_heartbeat = now + 1.0;
        }
        waitset.wait(DDS_MSECS(250));
        loads.clear();
        load_reader.take(loads);
        for (const auto& l : loads) {
            ++hb.samples_received;
            const auto it = records.find(l.section_id);
            if (it == records.end() || l.iteration > 0) continue;  // a trial is not the step's load
            auto& r = it->second;
            if (l.iteration == windloads_MOTION_ROLLBACK) {
                // The section went back to step l.step: the steps after it will be committed again.
                if (!(l.status & windloads_LOAD_REJECTED)) r.next_step = std::min<long long>(r.next_step, l.step + 1);
                continue;
            }
            r.file << l.step << ',' << l.iteration << ',' << l.time << ',' << l.drag << ',' << l.lift << ',' << l.moment << ','
                   << l.drag_quasi_static << ',' << l.lift_quasi_static << ',' << l.moment_quasi_static << ','
                   << l.drag_self_excited << ',' << l.lift_self_excited << ',' << l.moment_self_excited << ','
                   << l.drag_buffeting << ',' << l.lift_buffeting << ',' << l.moment_buffeting << ','
                   << l.influence_length << ',' << l.effective_angle << ',' << l.status << ',' << l.compute_time << '\n';
            ++r.rows;
            if (l.status & windloads_LOAD_INVALID_MASK) {
                ++r.invalid;
                continue;
            }
            ++r.valid;
            if (l.step < r.next_step) {
                ++r.duplicate;
            } else {
                r.missing += l.step - r.next_step;
                r.next_step = l.step + 1;
            }
            hb.last_step = std::max<long long>(hb.last_step, l.step);
        }
        source.take(hb_reader);
        if (source.done(complete())) break;
    }
    hb.state = windloads_NODE_FINISHED;
    hb_writer.write(hb);

    bool ok = source.finished();
    std::printf("windloads-record: %s\n", out.c_str());
    std::printf("  %8s %10s %10s %8s %8s %10s\n", "section", "rows", "steps", "missing", "dupl.", "invalid");
    for (auto& [id, r] : records) {
        if (source.finished()) r.missing += std::max<long long>(0, source.last_step() + 1 - r.next_step);
        r.file.close();
        ok = ok && r.missing == 0 && r.duplicate == 0;
        std::printf("  %8d %10lld %10lld %8lld %8lld %10lld\n", id, r.rows, r.valid, r.missing, r.duplicate, r.invalid);
    }
    if (!source.finished()) std::printf("  stopped before the motion source finished\n");
    std::printf("record %s\n", ok ? "complete" : "INCOMPLETE");
    std::printf("windloads-record: cpu_s=%.3f\n", nodes::process_cpu_seconds());
    return ok ? nodes::kExitOk : nodes::kExitIncomplete;
}

}  // namespace

int main(int argc, char** argv) {
    return nodes::run_main("windloads-record", [&] { return run(argc, argv); });
}
