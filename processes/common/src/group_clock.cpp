#include "stride/node/group_clock.hpp"

#include <stride/sim_clock_t.hpp>

#include <chrono>

#include "stride/lcmtypes/checked.hpp"

namespace stride::node {

GroupClock::GroupClock(lcm::LCM& lcm, int wait_ms) : lcm_(lcm) {
    sub_ = lcm_.subscribe("SIM_CLOCK", &GroupClock::onClock, this);
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(wait_ms);
    while (sim_utime_ < 0 && std::chrono::steady_clock::now() < end) lcm_.handleTimeout(20);
}

GroupClock::~GroupClock() {
    if (sub_ != nullptr) lcm_.unsubscribe(sub_);
}

void GroupClock::onClock(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    sim_clock_t m;
    // Untrusted like every input: only a well-formed clock moves the stamp, and never backwards.
    if (!lcmtypes::safeDecode(rbuf->data, rbuf->data_size, m).ok()) return;
    if (m.utime > sim_utime_) sim_utime_ = m.utime;
}

int64_t GroupClock::nowUs() {
    while (lcm_.handleTimeout(0) > 0) {
    }
    if (sim_utime_ >= 0) return sim_utime_;
    return std::chrono::duration_cast<std::chrono::microseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
}

}  // namespace stride::node
