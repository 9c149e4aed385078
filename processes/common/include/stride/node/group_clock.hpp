#pragma once
// GroupClock: the time a one-shot tool (teleop, push, nav) stamps its messages with, in the clock
// of the group it joined. A lockstep group's processes refuse input stamped later than the
// simulator's next step (CHANNEL/future), so a wall-clock stamp would be dropped there: while the
// group's SIM_CLOCK is heard, the newest simulated time is used, else CLOCK_REALTIME (a wall-clock
// group, or the robot).

#include <lcm/lcm-cpp.hpp>

#include <cstdint>

namespace stride::node {

class GroupClock {
  public:
    // Listens for SIM_CLOCK on `lcm` and waits up to `wait_ms` for the first one.
    explicit GroupClock(lcm::LCM& lcm, int wait_ms = 300);
    GroupClock(const GroupClock&) = delete;
    GroupClock& operator=(const GroupClock&) = delete;
    ~GroupClock();

    // Handles what is queued (never blocks), then: the newest simulated µs, or wall µs.
    int64_t nowUs();
    bool lockstep() const { return sim_utime_ >= 0; }

  private:
    void onClock(const lcm::ReceiveBuffer* rbuf, const std::string& channel);

    lcm::LCM& lcm_;
    lcm::Subscription* sub_ = nullptr;
    int64_t sim_utime_ = -1;
};

}  // namespace stride::node
