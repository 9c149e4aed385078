#pragma once
// GroupClock: the time a one-shot tool (teleop, push, nav) stamps its messages with, in the clock
// of the group it joined. A lockstep group's processes refuse input stamped later than the
// simulator's next step (CHANNEL/future), so a wall-clock stamp would be dropped there: while the
// group's SIM_CLOCK is heard, the newest simulated time is used, else CLOCK_REALTIME (a wall-clock
// group, or the robot).

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <cstdio>
#include <string>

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

// The one-shot tools' (push, nav) publish: opens LCM at `url` (empty: LCM_DEFAULT_URL), stamps
// `msg` in the group's clock and publishes it once on `channel`. Returns the process exit code;
// errors and the result are printed as "<tool>: ...", `what` describing the message.
template <typename Msg>
int publishOnce(const char* tool, const std::string& url, const std::string& channel, Msg& msg,
                const std::string& what) {
    lcm::LCM lc(url);
    if (!lc.good()) {
        std::fprintf(stderr,
                     "%s: cannot open LCM (%s): check LCM_DEFAULT_URL and that a "
                     "multicast route exists (or run inside the group's namespace)\n",
                     tool, url.empty() ? "LCM_DEFAULT_URL" : url.c_str());
        return 1;
    }
    // Stamped in the group's clock: a lockstep group refuses wall-clock stamps as "future".
    GroupClock clock(lc);
    msg.utime = clock.nowUs();
    if (lc.publish(channel, &msg) != 0) {
        std::fprintf(stderr, "%s: publishing on %s failed\n", tool, channel.c_str());
        return 1;
    }
    std::printf("%s: published %s on %s\n", tool, what.c_str(), channel.c_str());
    return 0;
}

}  // namespace stride::node
