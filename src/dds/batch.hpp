// Batches: the samples of every section a process hosts as one DDS sample per tick each way
// (idl/windloads.idl, MotionBatch and LoadBatch).  Transport only: a batch carries the
// per-section samples unchanged, and what reads one gets the per-section samples back, so every
// node keeps one piece of code per idea (a load is handled the same however it travelled).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dds/topics.hpp"

namespace windloads::dds {

constexpr std::uint32_t kBatchMax = windloads_BATCH_MAX_SECTIONS;

// A group's MotionBatch samples go in its partition "windloads_group_<id>": a process receives
// its own batches only.
std::string group_partition(int group_id);

template <typename Batch>
struct BatchOf;
template <>
struct BatchOf<windloads_MotionBatch> {
    using Item = windloads_Motion;
    static auto& items(windloads_MotionBatch& b) { return b.motions; }
    static const auto& items(const windloads_MotionBatch& b) { return b.motions; }
};
template <>
struct BatchOf<windloads_LoadBatch> {
    using Item = windloads_Load;
    static auto& items(windloads_LoadBatch& b) { return b.loads; }
    static const auto& items(const windloads_LoadBatch& b) { return b.loads; }
};

// Collects one group's samples and writes them as one batch (or several, kBatchMax entries
// each) on flush(); no allocation after construction.
template <typename Batch>
class BatchWriter {
public:
    using Item = typename BatchOf<Batch>::Item;
    BatchWriter(const Participant& participant, const Topic<Batch>& topic, int group_id, const Qos& qos)
        : writer_(participant, topic, qos), group_(group_id) {}
    void add(const Item& item) {
        if (count_ == kBatchMax) flush();
        items_[count_++] = item;
    }
    void flush() {
        if (count_ == 0) return;
        Batch b{};
        b.group_id = group_;
        auto& seq = BatchOf<Batch>::items(b);
        seq._buffer = items_.data();
        seq._length = seq._maximum = count_;
        seq._release = false;
        count_ = 0;
        writer_.write(b);
    }
    int group() const { return group_; }
    const Writer<Batch>& writer() const { return writer_; }

private:
    Writer<Batch> writer_;
    int group_;
    std::array<Item, kBatchMax> items_{};
    std::uint32_t count_ = 0;
};

// Takes every batch the reader has and appends its entries to out; returns how many entries.
template <typename Batch>
std::size_t take_unbatched(const Reader<Batch>& reader, std::vector<typename BatchOf<Batch>::Item>& out) {
    std::size_t n = 0;
    reader.take_each([&](const Batch& b) {
        const auto& seq = BatchOf<Batch>::items(b);
        for (std::uint32_t i = 0; i < seq._length; ++i) out.push_back(seq._buffer[i]);
        n += seq._length;
    });
    return n;
}

// What a motion source writes through: each section's motions in its own partition (plain
// Motion), except for the sections whose heartbeat names a group (group_id >= 0: served with
// others in one process), whose motions go into the group's MotionBatch; flush() sends the
// batches (one per group per tick).
class MotionOut {
public:
    MotionOut(const Participant& participant, const Topic<windloads_Motion>& topic, const std::vector<int>& sections);
    // Section `section` is served in group `group` (< 0: plain); the group's writer is made on
    // first use, on `batch_topic`.
    void set_group(int section, int group, const Participant& participant, const Topic<windloads_MotionBatch>& batch_topic);
    void write(const windloads_Motion& m);
    void flush();
    // Writers (plain or batch) that a section will be reached through but that have matched no
    // reader yet.
    std::size_t unmatched() const;
    std::size_t groups() const { return batches_.size(); }
    bool batched(int section) const;

private:
    SectionWriters<windloads_Motion> plain_;
    std::vector<std::unique_ptr<BatchWriter<windloads_MotionBatch>>> batches_;
    std::map<int, std::size_t> batch_of_;  // section -> index in batches_
};

// What reads loads: plain Load samples and LoadBatch entries, handed out the same way.
class LoadIn {
public:
    LoadIn(const Participant& participant, const Topic<windloads_Load>& topic, const Topic<windloads_LoadBatch>& batch_topic,
           const Qos& qos);
    // Appends every load taken (plain ones first); returns how many.
    std::size_t take(std::vector<windloads_Load>& out) const;
    // Both read conditions with the same attach id.
    void attach(const WaitSet& waitset, std::intptr_t attach_id) const;
    std::uint32_t matched_writers() const { return plain_.matched_writers(); }
    std::uint32_t matched_batch_writers() const { return batched_.matched_writers(); }

private:
    Reader<windloads_Load> plain_;
    Reader<windloads_LoadBatch> batched_;
    ReadCondition plain_ready_, batched_ready_;
};

}  // namespace windloads::dds
