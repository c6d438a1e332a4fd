// windloads-section: the wind loads of one deck section, served over DDS (see --help).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>

#include "aero/state_codec.hpp"
#include "nodes/node_support.hpp"
#include "nodes/section_service.hpp"
#include "wind/gust_buffer.hpp"

using namespace windloads;
namespace fs = std::filesystem;

namespace {

const char* kUsage = R"(Usage: windloads-section --span FILE --section ID [options]

One deck section of a span: subscribes to the Motion topic (and to the Gust topic when the span's
gust source is 'dds'), computes the section's wind loads with the indicial model for each motion
step, and publishes them on the Load topic. Every motion step is committed: the state advances
once per step. A gust sample is paired with a motion by interpolating the buffered, time-stamped
gust samples at the motion's time; with no gust source the gust is zero. A motion whose gust has
not arrived waits for it (the generator may be restarting); with the span's gust.timeout_s set,
it waits that long and then uses zero gust, flagged 'gust unavailable' (512).

Coupling (Motion.iteration): 0 an explicit step (computed and committed); >= 1 a trial, the
load from the committed state, which stays; -1 commit the step with its last trial's input (the
committed load comes back with iteration -1, equal to the last trial's bit for bit); -2 roll back
to the state committed after the given step (the last 256 are kept).

Checkpoints: with --checkpoint FILE the committed state is written (atomically) every
--checkpoint-every committed steps (default 1), before that step's load goes out, and on
SIGTERM; --resume restarts from FILE when it exists.

Faults: a sample with a non-finite value gets a Load flagged invalid and does not advance the
state; a duplicate or out-of-order step is rejected and counted (the last step sent again is
answered again with the same load: a source resends to a restarted node); a step gap is flagged on the
next load; a sample for a section not in the span is ignored and counted. All counters are in the
Heartbeat topic. Exits when the motion source reports it has finished, or on SIGINT/SIGTERM.

Options:
  --span FILE         span configuration (config/spans/*.yaml)
  --section ID        this node's section id in the span
  --domain N          DDS domain id (default: the span's dds.domain_id)
  --dds-config FILE   Cyclone DDS XML (default: $CYCLONEDDS_URI, else config/dds/loopback.xml)
  --checkpoint FILE   where to keep the committed state
  --checkpoint-every N  committed steps between checkpoints (default 1)
  --resume            start from the checkpoint FILE if it exists
  --rt-priority N     SCHED_FIFO at priority N when permitted
  --cpu N             pin to CPU N when permitted
  --mlock             lock all memory when permitted
  --help              this text

Exit status: 0 done, 1 DDS or I/O failure, 2 bad option or config or checkpoint.
)";

int run(int argc, char** argv) {
    dds::ShutdownSignal signal;  // before any thread starts
    const nodes::Args args(argc, argv, kUsage,
                           {"--span", "--section", "--domain", "--dds-config", "--checkpoint", "--checkpoint-every", "--rt-priority", "--cpu"},
                           {"--resume", "--mlock"});
    const auto span = nodes::load_span(args);
    const long id = args.integer("--section", -1);
    const config::SectionConfig* section = span.section(static_cast<int>(id));
    if (!args.has("--section")) throw nodes::UsageError("missing --section (see --help)");
    if (!section) throw config::ConfigError(span.file + ": no section with id " + std::to_string(id));
    const aero::SectionModel model(config::section_parameters(span, *section));
    nodes::SectionService service(model, section->influence_length);
    const std::string checkpoint_file = args.value("--checkpoint");
    const long checkpoint_every = args.integer("--checkpoint-every", 1);
    if (checkpoint_every < 1) throw nodes::UsageError("--checkpoint-every: expected >= 1");
    if (args.has("--resume")) {
        if (checkpoint_file.empty()) throw nodes::UsageError("--resume needs --checkpoint FILE");
        if (fs::exists(checkpoint_file)) {
            try {
                service.restore(nodes::read_file(checkpoint_file));
            } catch (const aero::CheckpointError& e) {
                throw config::ConfigError(checkpoint_file + ": " + e.what());
            }
            std::fprintf(stderr, "windloads-section %d: resumed from %s at committed step %lld\n", section->id,
                         checkpoint_file.c_str(), service.last_committed_step());
        }
    }
    long long checkpointed = service.last_committed_step();
    auto save = [&](bool force) {
        if (checkpoint_file.empty() || service.last_committed_step() == checkpointed) return;
        if (!force && service.last_committed_step() - checkpointed < checkpoint_every) return;
        nodes::write_file_atomically(checkpoint_file, service.checkpoint());
        checkpointed = service.last_committed_step();
    };

    nodes::configure_realtime("windloads-section", static_cast<int>(args.integer("--rt-priority", 0)),
                              static_cast<int>(args.integer("--cpu", -1)), args.has("--mlock"));
    nodes::NodeContext node(span, nodes::domain_of(args, span), signal);
    const dds::Reader<windloads_Motion> motion_reader(node.participant, node.motion(),
                                                      dds::section_reader_qos<windloads_Motion>(section->id));
    const dds::Writer<windloads_Load> load_writer(node.participant, node.load(), dds::load_writer_qos());
    const dds::ReadCondition motion_ready(motion_reader);
    node.waitset.attach(motion_ready, 2);
    std::unique_ptr<dds::Reader<windloads_Gust>> gust_reader;
    std::unique_ptr<dds::ReadCondition> gust_ready;
    if (span.gust_from_dds) {
        gust_reader = std::make_unique<dds::Reader<windloads_Gust>>(node.participant, node.gust(),
                                                                    dds::section_reader_qos<windloads_Gust>(section->id));
        gust_ready = std::make_unique<dds::ReadCondition>(*gust_reader);
        node.waitset.attach(*gust_ready, 3);
    }
    const auto& waitset = node.waitset;
    const auto& hb_writer = node.heartbeat_writer;
    const auto& hb_reader = node.heartbeat_reader;

    wind::GustBuffer gusts;
    std::vector<windloads_Gust> gust_batch;
    auto drain_gusts = [&] {
        if (!gust_reader) return;
        gust_batch.clear();
        gust_reader->take(gust_batch);
        for (const auto& g : gust_batch) {
            if (g.section_id == section->id && std::isfinite(g.time) && std::isfinite(g.u) && std::isfinite(g.w)) {
                gusts.add({g.time, g.u, g.w});
            }
        }
    };

    nodes::MotionSourceWatch source;
    double next_heartbeat = 0.0;
    std::vector<windloads_Motion> motions;
    auto& hb = service.counters();
    hb = nodes::heartbeat(windloads_NODE_SECTION, section->id, windloads_NODE_RUNNING);

    // Motions in arrival order.  One that needs a gust waits for the sample covering its time
    // (the generator may be late, or restarting): the load is never computed with a made-up gust
    // unless the span's gust.timeout_s says so, and then it is flagged.  New motions are taken
    // only when none waits; meanwhile the Motion reader keeps the newest 256 (older ones become a
    // flagged step gap).
    std::deque<windloads_Motion> pending;
    double front_since = 0.0;  // when the first pending motion began to wait
    auto needs_gust = [&](const windloads_Motion& m) { return gust_reader && m.iteration >= 0 && std::isfinite(m.time); };
    auto handle_pending = [&] {
        while (!pending.empty()) {
            const windloads_Motion& m = pending.front();
            std::uint32_t extra = 0;
            double u = 0.0, w = 0.0;
            if (needs_gust(m)) {  // a commit reuses its trial's gust, a rollback needs none
                if (gusts.covers(m.time)) {
                    const auto g = gusts.at(m.time);
                    u = g.u;
                    w = g.w;
                } else if (span.gust_timeout && nodes::now_seconds() - front_since >= *span.gust_timeout) {
                    extra |= windloads_LOAD_GUST_UNAVAILABLE;
                } else {
                    return;
                }
            }
            if (const auto load = service.handle(m, u, w, extra)) {
                save(false);  // the committed state is on disk before its load goes out
                load_writer.write(*load);
            }
            pending.pop_front();
            front_since = nodes::now_seconds();
        }
    };

    while (!signal.requested()) {
        const double now = nodes::now_seconds();
        if (now >= next_heartbeat) {
            hb.last_step = service.last_committed_step();
            hb_writer.write(hb);
            next_heartbeat = now + 1.0;
        }
        double wait_s = 0.25;
        if (!pending.empty() && span.gust_timeout) wait_s = std::clamp(front_since + *span.gust_timeout - now, 0.001, wait_s);
        waitset.wait(static_cast<dds_duration_t>(wait_s * 1e9));
        drain_gusts();
        if (pending.empty()) {
            motions.clear();
            motion_reader.take(motions);
            for (const auto& m : motions) {
                if (m.section_id == section->id) pending.push_back(m);
                else if (!span.section(m.section_id)) ++hb.unknown_section;
            }
            front_since = nodes::now_seconds();
        }
        handle_pending();
        source.take(hb_reader);
        if (source.done(service.last_committed_step() >= source.last_step())) break;
    }
    save(true);
    hb.state = windloads_NODE_FINISHED;
    hb.last_step = service.last_committed_step();
    hb_writer.write(hb);
    std::fprintf(stderr, "windloads-section %d: %lld samples, cpu_s=%.3f\n", section->id,
                 static_cast<long long>(hb.samples_received), nodes::process_cpu_seconds());
    if (hb.rejected_duplicate || hb.rejected_out_of_order || hb.non_finite_inputs || hb.step_gaps || hb.unknown_section) {
        std::fprintf(stderr,
                     "windloads-section %d: %lld duplicate, %lld out-of-order, %lld non-finite, %lld gaps, %lld unknown-section samples\n",
                     section->id, static_cast<long long>(hb.rejected_duplicate),
                     static_cast<long long>(hb.rejected_out_of_order), static_cast<long long>(hb.non_finite_inputs),
                     static_cast<long long>(hb.step_gaps), static_cast<long long>(hb.unknown_section));
    }
    return nodes::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
    return nodes::run_main("windloads-section", [&] { return run(argc, argv); });
}
