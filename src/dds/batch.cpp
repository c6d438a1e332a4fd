#include "dds/batch.hpp"

namespace windloads::dds {

std::string group_partition(int group_id) { return "windloads_group_" + std::to_string(group_id); }

MotionOut::MotionOut(const Participant& participant, const Topic<windloads_Motion>& topic, const std::vector<int>& sections)
    : plain_(participant, topic, sections) {}

void MotionOut::set_group(int section, int group, const Participant& participant, const Topic<windloads_MotionBatch>& batch_topic) {
    if (group < 0) {
        batch_of_.erase(section);
        return;
    }
    std::size_t k = 0;
    while (k < batches_.size() && batches_[k]->group() != group) ++k;
    if (k == batches_.size()) {
        Qos q = motion_qos();
        const std::string p = group_partition(group);
        dds_qset_partition1(q.get(), p.c_str());
        batches_.push_back(std::make_unique<BatchWriter<windloads_MotionBatch>>(participant, batch_topic, group, q));
    }
    batch_of_[section] = k;
}

bool MotionOut::batched(int section) const { return batch_of_.count(section) != 0; }

void MotionOut::write(const windloads_Motion& m) {
    const auto it = batch_of_.find(m.section_id);
    if (it == batch_of_.end()) return plain_.write(m);
    batches_[it->second]->add(m);
}

void MotionOut::flush() {
    for (auto& b : batches_) b->flush();
}

std::size_t MotionOut::unmatched() const {
    std::size_t n = plain_.unmatched();
    for (const auto& b : batches_) n += b->writer().matched_readers() == 0 ? 1 : 0;
    return n;
}

LoadIn::LoadIn(const Participant& participant, const Topic<windloads_Load>& topic, const Topic<windloads_LoadBatch>& batch_topic,
               const Qos& qos)
    : plain_(participant, topic, qos), batched_(participant, batch_topic, qos), plain_ready_(plain_), batched_ready_(batched_) {}

std::size_t LoadIn::take(std::vector<windloads_Load>& out) const { return plain_.take(out) + take_unbatched(batched_, out); }

void LoadIn::attach(const WaitSet& waitset, std::intptr_t attach_id) const {
    waitset.attach(plain_ready_, attach_id);
    waitset.attach(batched_ready_, attach_id);
}

}  // namespace windloads::dds
