// A thin C++ layer over the Cyclone DDS C API: move-only owners of entities and QoS, errors as
// exceptions carrying dds_strretcode, typed reader and writer, and a waitset that a guard
// condition wakes for a clean shutdown.  No model code here: transport only.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace windloads::dds {

// An error returned by the C API; what() names the call and dds_strretcode's text.
class DdsError : public std::runtime_error {
public:
    DdsError(const std::string& call, dds_return_t code);
    dds_return_t code() const { return code_; }

private:
    dds_return_t code_;
};

// Throws DdsError when rc is negative (an error code), returns it otherwise.
dds_return_t check(dds_return_t rc, const char* call);

using Qos = std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)>;
Qos make_qos();

// Owner of one entity: deleted (with its children) when the owner goes.
class Entity {
public:
    Entity() = default;
    explicit Entity(dds_entity_t handle) : handle_(handle) {}
    Entity(const Entity&) = delete;
    Entity& operator=(const Entity&) = delete;
    Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
    Entity& operator=(Entity&& other) noexcept;
    ~Entity();
    dds_entity_t handle() const { return handle_; }

private:
    dds_entity_t handle_ = 0;
};

class Participant : public Entity {
public:
    explicit Participant(dds_domainid_t domain);
};

// Maps a generated (idlc) type to its topic descriptor and to the QoS of its readers and
// writers; specialised in topics.hpp.
template <typename T>
struct TopicDescriptor;

template <typename T>
class Topic : public Entity {
public:
    Topic(const Participant& participant, const std::string& name)
        : Entity(check(dds_create_topic(participant.handle(), &TopicDescriptor<T>::get(), name.c_str(), nullptr, nullptr),
                       "dds_create_topic")) {}
};

template <typename T>
class Writer : public Entity {
public:
    Writer(const Participant& participant, const Topic<T>& topic)
        : Writer(participant, topic, TopicDescriptor<T>::qos()) {}
    Writer(const Participant& participant, const Topic<T>& topic, const Qos& qos)
        : Entity(check(dds_create_writer(participant.handle(), topic.handle(), qos.get(), nullptr), "dds_create_writer")) {}
    void write(const T& sample) const { check(dds_write(handle(), &sample), "dds_write"); }
    std::uint32_t matched_readers() const {
        dds_publication_matched_status_t st;
        check(dds_get_publication_matched_status(handle(), &st), "dds_get_publication_matched_status");
        return st.current_count;
    }
};

template <typename T>
class Reader : public Entity {
public:
    Reader(const Participant& participant, const Topic<T>& topic)
        : Reader(participant, topic, TopicDescriptor<T>::qos()) {}
    Reader(const Participant& participant, const Topic<T>& topic, const Qos& qos)
        : Entity(check(dds_create_reader(participant.handle(), topic.handle(), qos.get(), nullptr), "dds_create_reader")) {}

    // Takes every available sample with valid data and appends it to out; returns how many.
    std::size_t take(std::vector<T>& out) const {
        constexpr std::size_t kBatch = 64;
        std::size_t taken = 0;
        for (;;) {
            T samples[kBatch];
            void* buffers[kBatch];
            dds_sample_info_t infos[kBatch];
            for (std::size_t i = 0; i < kBatch; ++i) buffers[i] = &samples[i];
            const dds_return_t n = check(dds_take(handle(), buffers, infos, kBatch, kBatch), "dds_take");
            for (dds_return_t i = 0; i < n; ++i) {
                if (infos[i].valid_data) {
                    out.push_back(samples[i]);
                    ++taken;
                }
            }
            if (static_cast<std::size_t>(n) < kBatch) return taken;
        }
    }
    // Takes every available sample with valid data on loan from Cyclone and hands each to f
    // (the way for types with sequences, which buffers of the caller's would have to own);
    // returns how many.
    template <typename F>
    std::size_t take_each(F&& f) const {
        constexpr std::size_t kBatch = 16;
        std::size_t taken = 0;
        for (;;) {
            void* buffers[kBatch] = {};
            dds_sample_info_t infos[kBatch];
            const dds_return_t n = check(dds_take(handle(), buffers, infos, kBatch, kBatch), "dds_take");
            for (dds_return_t i = 0; i < n; ++i) {
                if (infos[i].valid_data) {
                    f(*static_cast<const T*>(buffers[i]));
                    ++taken;
                }
            }
            if (n > 0) dds_return_loan(handle(), buffers, n);
            if (static_cast<std::size_t>(n) < kBatch) return taken;
        }
    }
    std::uint32_t matched_writers() const {
        dds_subscription_matched_status_t st;
        check(dds_get_subscription_matched_status(handle(), &st), "dds_get_subscription_matched_status");
        return st.current_count;
    }
};

// Triggers when its reader has any sample.
class ReadCondition : public Entity {
public:
    explicit ReadCondition(const Entity& reader);
};

class GuardCondition : public Entity {
public:
    explicit GuardCondition(const Participant& participant);
    void trigger() const;
    bool triggered() const;
};

class WaitSet : public Entity {
public:
    explicit WaitSet(const Participant& participant);
    // attach_id comes back from wait() when the entity triggers.
    void attach(const Entity& entity, std::intptr_t attach_id) const;
    // Blocks until something attached triggers or the timeout passes; returns the attach ids.
    std::vector<std::intptr_t> wait(dds_duration_t timeout) const;
};

// SIGINT and SIGTERM become a guard condition trigger: blocked in every thread and received by a
// dedicated sigwait thread (a signal handler may not call into DDS).  Construct it before any
// other thread starts (i.e. before the participant).
class ShutdownSignal {
public:
    ShutdownSignal();
    ~ShutdownSignal();
    ShutdownSignal(const ShutdownSignal&) = delete;
    ShutdownSignal& operator=(const ShutdownSignal&) = delete;
    // Arms the trigger: a later signal sets this guard condition (kept alive by the caller).
    void connect(const GuardCondition& guard);
    bool requested() const;
    int signal_number() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Selects the Cyclone DDS configuration: the file given (a path, or a name such as "shm" looked
// up as windloads/config/search_path.hpp says), else $CYCLONEDDS_URI as set, else the shipped
// loopback configuration.  Throws config::ConfigError for a name or file that is not there.
void select_configuration(const std::string& file);

}  // namespace windloads::dds
