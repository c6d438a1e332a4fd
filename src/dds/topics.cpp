#include "dds/topics.hpp"

#include <utility>

namespace windloads::dds {

namespace {
Qos reliable_volatile() {
    Qos q = make_qos();
    dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
    dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
    return q;
}
// Best effort, volatile, keep-last `depth`: what nobody waits for (a monitor and its summaries).
Qos best_effort_volatile(Qos q, int depth) {
    dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, depth);
    return q;
}
}  // namespace

Qos motion_qos() {
    Qos q = reliable_volatile();
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 256);
    return q;
}

Qos gust_qos() {
    Qos q = reliable_volatile();
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 4096);
    return q;
}

Qos load_qos() {
    Qos q = reliable_volatile();
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_ALL, 0);
    return q;
}

Qos load_writer_qos() {
    Qos q = load_qos();
    dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
    // Keep-all history (flow control, nothing dropped); what a late-joining reader is given: the
    // last kLoadHistoryDepth loads of every section (instance).
    dds_qset_durability_service(q.get(), 0, DDS_HISTORY_KEEP_LAST, kLoadHistoryDepth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
    return q;
}

Qos recorder_load_reader_qos() {
    Qos q = load_qos();
    dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
    return q;
}

Qos heartbeat_qos() {
    Qos q = reliable_volatile();
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
    const auto lease = static_cast<dds_duration_t>(kHeartbeatLeaseSeconds * 1e9);
    dds_qset_liveliness(q.get(), DDS_LIVELINESS_AUTOMATIC, lease);
    dds_qset_deadline(q.get(), lease);
    return q;
}

Qos timing_qos() {
    Qos q = reliable_volatile();
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
    return q;
}

Qos summary_qos() { return best_effort_volatile(make_qos(), 1); }

Qos monitor_reader_qos(Qos base, int depth) { return best_effort_volatile(std::move(base), depth); }

std::string section_partition(int section_id) { return "windloads_section_" + std::to_string(section_id); }

}  // namespace windloads::dds
