// What the three node executables share: argument parsing, the span's topics on one participant,
// heartbeats, the mapping between wire types and the model, and the error-to-exit-code edge.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "windloads/aero/section_model.hpp"
#include "cli/args.hpp"
#include "config/span.hpp"
#include "dds/batch.hpp"
#include "dds/entity.hpp"
#include "dds/topics.hpp"

namespace windloads::nodes {

using cli::Args;
using cli::UsageError;
using cli::kExitOk;
using cli::kExitFailure;
using cli::kExitBadInput;
using cli::kExitPeerTimeout;
using cli::kExitIncomplete;
using cli::run_main;

// What every node has: the span's topics on one participant (domain from the span, or --domain),
// its heartbeat writer and reader, and a waitset woken by SIGINT/SIGTERM (attach id 0) and by
// heartbeats (attach id 1).  Nodes attach their own data readers from id 2 on.
struct NodeContext {
    NodeContext(const config::SpanConfig& span, int domain, dds::ShutdownSignal& signal);
    static constexpr std::intptr_t kShutdown = 0, kHeartbeat = 1;
    // The data topics are created on first use: with DDS Security a node may only create the
    // topics its permissions name.
    const dds::Topic<windloads_Motion>& motion();
    const dds::Topic<windloads_Gust>& gust();
    const dds::Topic<windloads_Load>& load();
    const dds::Topic<windloads_MotionBatch>& motion_batch();
    const dds::Topic<windloads_LoadBatch>& load_batch();
    const dds::Topic<windloads_Timing>& timing();
    const dds::Topic<windloads_SectionSummary>& summary();

    config::TopicNames names;
    dds::Participant participant;
    std::optional<dds::Topic<windloads_Motion>> motion_topic;
    std::optional<dds::Topic<windloads_Gust>> gust_topic;
    std::optional<dds::Topic<windloads_Load>> load_topic;
    std::optional<dds::Topic<windloads_MotionBatch>> motion_batch_topic;
    std::optional<dds::Topic<windloads_LoadBatch>> load_batch_topic;
    std::optional<dds::Topic<windloads_Timing>> timing_topic;
    std::optional<dds::Topic<windloads_SectionSummary>> summary_topic;
    dds::Topic<windloads_Heartbeat> heartbeat;
    dds::Writer<windloads_Heartbeat> heartbeat_writer;
    dds::Reader<windloads_Heartbeat> heartbeat_reader;
    dds::GuardCondition shutdown;
    dds::WaitSet waitset;
    dds::ReadCondition heartbeat_ready;
};

// Common options of every node: --span, --dds-config, --domain.
config::SpanConfig load_span(const Args& args);
int domain_of(const Args& args, const config::SpanConfig& span);

windloads_Heartbeat heartbeat(windloads_NodeKind kind, int section_id, windloads_NodeState state);

// Reads the heartbeats for the motion source's "finished" and its last step.  A node that serves
// the motion source (section, recorder) is done once it has handled every step up to that one,
// or a grace time after the source finished (steps that never come).
class MotionSourceWatch {
public:
    void take(const dds::Reader<windloads_Heartbeat>& reader);
    bool finished() const { return last_step_ >= -1; }
    long long last_step() const { return last_step_; }
    // The newest step the source has said it published (-1: none yet, or no heartbeat seen).
    long long latest_step() const { return latest_step_; }
    bool heard() const { return heard_; }
    bool done(bool handled_up_to_last_step) const;

private:
    std::vector<windloads_Heartbeat> beats_;
    long long last_step_ = -2;  // -2: not finished; -1: finished before any step
    long long latest_step_ = -1;
    bool heard_ = false;
    double finished_at_ = 0.0;
};

// Model <-> wire.
aero::SectionInput section_input(const windloads_Motion& m, double u, double w);
windloads_Load load_sample(const windloads_Motion& m, const aero::SectionLoads& loads, double influence_length,
                           std::uint32_t extra_status, double compute_time);

// Whole files: read, and written through a temporary and a rename (never half a file).
std::vector<std::uint8_t> read_file(const std::string& path);
void write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes);

// Real-time settings, each optional: SCHED_FIFO at priority (> 0), pinned to cpu (>= 0), all
// memory locked.  What is not permitted is said in one line on stderr; the run goes on without it.
// With SCHED_FIFO, Cyclone's own threads (receive, delivery, timed events) are given it too, at
// dds_priority (-1: the node's; 0: left as they are created), through the Threads settings of
// the Cyclone configuration (appended to $CYCLONEDDS_URI): call it before the participant.
void configure_realtime(const char* who, int priority, int cpu, bool lock_memory, int dds_priority = -1);

// The Cyclone configuration fragment that schedules its threads SCHED_FIFO at priority.
std::string dds_threads_fragment(int priority);

// CPU time (user + system) this process has used [s].
double process_cpu_seconds();

// Times this process has blocked and been woken again (voluntary context switches, all threads).
long long process_wakeups();

// Seconds on the steady clock.
double now_seconds();

// Waits on the waitset until ready() or the timeout; false on timeout or shutdown.
bool wait_until(const dds::WaitSet& waitset, const dds::ShutdownSignal& signal, double timeout_seconds,
                const std::function<bool()>& ready);


}  // namespace windloads::nodes
