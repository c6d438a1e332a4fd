#include "nodes/section_service.hpp"

#include <cmath>
#include <limits>

#include "aero/state_codec.hpp"
#include "nodes/node_support.hpp"

namespace windloads::nodes {

namespace {
constexpr std::size_t kRollbackDepth = 256;
}

SectionService::SectionService(const aero::SectionModel& model, double influence_length)
    : model_(model),
      influence_length_(influence_length),
      fingerprint_(aero::state_fingerprint(model.parameters())),
      state_(model.initial_state()) {
    committed_.emplace_back(-1, state_);
}

windloads_Load SectionService::reply(const windloads_Motion& m, const aero::SectionLoads& loads, std::uint32_t extra,
                                     double compute) {
    ++counters_.samples_published;
    return load_sample(m, loads, influence_length_, extra, compute);
}

windloads_Load SectionService::rejected(const windloads_Motion& m) {
    aero::SectionLoads nan;
    const double q = std::numeric_limits<double>::quiet_NaN();
    nan.quasi_static = nan.self_excited = nan.buffeting = nan.total = nan.nodal = {q, q, q};
    nan.effective_angle = q;
    ++counters_.rejected_out_of_order;
    return reply(m, nan, windloads_LOAD_REJECTED, 0.0);
}

void SectionService::remember_commit() {
    committed_.emplace_back(last_step_, state_);
    while (committed_.size() > kRollbackDepth) committed_.pop_front();
}

std::optional<windloads_Load> SectionService::handle(const windloads_Motion& m, double u, double w, std::uint32_t extra) {
    ++counters_.samples_received;
    if (m.iteration == windloads_MOTION_ROLLBACK) {
        for (auto it = committed_.rbegin(); it != committed_.rend(); ++it) {
            if (it->first == m.step) {
                state_ = it->second;
                last_step_ = m.step;
                committed_.erase(it.base(), committed_.end());
                trial_.reset();
                aero::SectionLoads none;
                return reply(m, none, 0, 0.0);
            }
        }
        return rejected(m);
    }
    if (m.iteration == windloads_MOTION_COMMIT) {
        if (!trial_ || trial_->step != m.step) {
            if (m.step == last_step_) {  // a commit sent again: already done
                ++counters_.rejected_duplicate;
                return std::nullopt;
            }
            return rejected(m);
        }
        const double start = now_seconds();
        const auto loads = model_.step(state_, trial_->input);
        const double compute = now_seconds() - start;
        last_step_ = m.step;
        trial_.reset();
        remember_commit();
        return reply(m, loads, 0, compute);
    }
    if (m.iteration < 0) return rejected(m);

    // An explicit step or a trial: for the step after the last committed one.
    if (m.step <= last_step_) {
        ++(m.step == last_step_ ? counters_.rejected_duplicate : counters_.rejected_out_of_order);
        return std::nullopt;
    }
    if (m.step > last_step_ + 1) {
        if (m.iteration > 0) return rejected(m);  // a trial must follow the committed step
        extra |= windloads_LOAD_STEP_GAP;
        ++counters_.step_gaps;
    }
    const auto input = section_input(m, u, w);
    const double start = now_seconds();
    const auto loads = m.iteration == windloads_MOTION_EXPLICIT ? model_.step(state_, input) : model_.trial(state_, input);
    const double compute = now_seconds() - start;
    if (!loads.valid()) {
        ++counters_.non_finite_inputs;  // the step stays open: a corrected sample is accepted
    } else if (m.iteration == windloads_MOTION_EXPLICIT) {
        last_step_ = m.step;
        remember_commit();
    } else {
        trial_ = Trial{m.step, input};
    }
    return reply(m, loads, extra, compute);
}

std::vector<std::uint8_t> SectionService::checkpoint() const { return aero::encode_state(state_, fingerprint_, last_step_); }

void SectionService::restore(const std::vector<std::uint8_t>& bytes) {
    std::int64_t step = -1;
    state_ = aero::decode_state(bytes, fingerprint_, step);
    last_step_ = step;
    trial_.reset();
    committed_.clear();
    committed_.emplace_back(last_step_, state_);
}

}  // namespace windloads::nodes
