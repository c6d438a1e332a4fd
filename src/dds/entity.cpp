#include "dds/entity.hpp"

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "windloads/config/search_path.hpp"

namespace windloads::dds {

DdsError::DdsError(const std::string& call, dds_return_t code)
    : std::runtime_error(call + " failed: " + dds_strretcode(code)), code_(code) {}

dds_return_t check(dds_return_t rc, const char* call) {
    if (rc < 0) throw DdsError(call, rc);
    return rc;
}

Qos make_qos() { return Qos(dds_create_qos(), &dds_delete_qos); }

Entity& Entity::operator=(Entity&& other) noexcept {
    if (this != &other) {
        if (handle_ > 0) dds_delete(handle_);
        handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
}

Entity::~Entity() {
    if (handle_ > 0) dds_delete(handle_);
}

Participant::Participant(dds_domainid_t domain)
    : Entity(check(dds_create_participant(domain, nullptr, nullptr), "dds_create_participant")) {}

ReadCondition::ReadCondition(const Entity& reader)
    : Entity(check(dds_create_readcondition(reader.handle(), DDS_ANY_STATE), "dds_create_readcondition")) {}

GuardCondition::GuardCondition(const Participant& participant)
    : Entity(check(dds_create_guardcondition(participant.handle()), "dds_create_guardcondition")) {}

void GuardCondition::trigger() const { check(dds_set_guardcondition(handle(), true), "dds_set_guardcondition"); }

bool GuardCondition::triggered() const {
    bool t = false;
    check(dds_read_guardcondition(handle(), &t), "dds_read_guardcondition");
    return t;
}

WaitSet::WaitSet(const Participant& participant)
    : Entity(check(dds_create_waitset(participant.handle()), "dds_create_waitset")) {}

void WaitSet::attach(const Entity& entity, std::intptr_t attach_id) const {
    check(dds_waitset_attach(handle(), entity.handle(), static_cast<dds_attach_t>(attach_id)), "dds_waitset_attach");
}

std::vector<std::intptr_t> WaitSet::wait(dds_duration_t timeout) const {
    dds_attach_t triggered[16];
    const dds_return_t n = check(dds_waitset_wait(handle(), triggered, 16, timeout), "dds_waitset_wait");
    std::vector<std::intptr_t> ids;
    for (dds_return_t i = 0; i < n && i < 16; ++i) ids.push_back(static_cast<std::intptr_t>(triggered[i]));
    return ids;
}

struct ShutdownSignal::Impl {
    sigset_t set{};
    std::atomic<int> received{0};
    std::atomic<dds_entity_t> guard{0};
    std::thread waiter;
};

ShutdownSignal::ShutdownSignal() : impl_(std::make_unique<Impl>()) {
    sigemptyset(&impl_->set);
    sigaddset(&impl_->set, SIGINT);
    sigaddset(&impl_->set, SIGTERM);
    sigaddset(&impl_->set, SIGUSR1);  // used by the destructor to release the waiter
    pthread_sigmask(SIG_BLOCK, &impl_->set, nullptr);
    impl_->waiter = std::thread([impl = impl_.get()] {
        int sig = 0;
        while (sigwait(&impl->set, &sig) == 0) {
            if (sig == SIGUSR1) return;
            impl->received = sig;
            if (const dds_entity_t g = impl->guard.load()) dds_set_guardcondition(g, true);
        }
    });
}

ShutdownSignal::~ShutdownSignal() {
    pthread_kill(impl_->waiter.native_handle(), SIGUSR1);
    impl_->waiter.join();
}

void ShutdownSignal::connect(const GuardCondition& guard) {
    impl_->guard = guard.handle();
    if (impl_->received) guard.trigger();  // a signal that came before the guard existed
}

bool ShutdownSignal::requested() const { return impl_->received != 0; }

int ShutdownSignal::signal_number() const { return impl_->received; }

void select_configuration(const std::string& file) {
    if (!file.empty()) {
        const auto path = std::filesystem::absolute(config::find_config(config::ConfigKind::dds, file));
        setenv("CYCLONEDDS_URI", ("file://" + path.string()).c_str(), 1);
    } else if (std::getenv("CYCLONEDDS_URI") == nullptr) {
        const auto path = config::find_config(config::ConfigKind::dds, "loopback");
        setenv("CYCLONEDDS_URI", ("file://" + std::filesystem::absolute(path).string()).c_str(), 1);
    }
}

}  // namespace windloads::dds
