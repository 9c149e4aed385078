#pragma once
// The simulator's side of lockstep: which participants still owe an answer for the current
// simulated time, and when to give up on one. Pure bookkeeping; the caller supplies wall time.
//
// Protocol (see processes/common/include/stride/node/node.hpp for the process side):
//  - a process announces itself with a hello (next_due = -1) until it sees a SIM_CLOCK;
//  - after each tick it reports next_due, the simulated time of its next tick;
//  - the simulator publishes SIM_CLOCK(t) and advances past t only when every live participant
//    has next_due > t. A participant silent for drop_after_s is dropped (and reported); it
//    rejoins with its next report.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace stride::common {

struct LockstepParams {
    double resend_after_s = 0.1;
    double drop_after_s = 2.0;
};

class LockstepBarrier {
  public:
    explicit LockstepBarrier(LockstepParams p) : params_(p) {}

    // A SIM_SYNC report: process `name` will next tick at next_due_us (-1: hello, due now);
    // period_us is its tick period (0: not given).
    void onReport(const std::string& name, int64_t next_due_us, int64_t wall_us,
                  int64_t period_us = 0);
    // Clock integrity: why a report cannot be participant `name`'s answer while the simulator is
    // at sim time t_us (-1: no clock published yet), or "" if it can. A hello is (utime and
    // next_due -1); an answer answers a clock already published (0 <= utime <= t_us) and names
    // the participant's next tick, within one of its periods (utime < next_due <= utime +
    // period), with the period it reported before. Refused reports must not touch the barrier.
    std::string checkReport(const std::string& name, int64_t utime_us, int64_t next_due_us,
                            int64_t period_us, int64_t t_us) const;
    // Longest tick period a participant may report (10 s): a longer one is not a lockstep loop.
    static constexpr int64_t kMaxPeriodUs = 10'000'000;

    // True when no live participant is due at or before sim time t_us.
    bool mayAdvance(int64_t t_us) const;
    // Names of live participants still due at t_us.
    std::vector<std::string> waitingFor(int64_t t_us) const;
    // Drops participants that have owed an answer for longer than drop_after_s since
    // `waiting_since_wall_us`; returns their names.
    std::vector<std::string> dropStale(int64_t t_us, int64_t waiting_since_wall_us,
                                       int64_t wall_us);
    bool shouldResend(int64_t last_send_wall_us, int64_t wall_us) const {
        return wall_us - last_send_wall_us > static_cast<int64_t>(params_.resend_after_s * 1e6);
    }
    bool has(const std::string& name) const { return parts_.count(name) > 0; }
    // Those of `expected` that have not announced themselves yet, in their order.
    std::vector<std::string> missing(const std::vector<std::string>& expected) const;
    std::vector<std::string> names() const;

  private:
    struct Participant {
        int64_t next_due_us = -1;
        int64_t last_report_wall_us = 0;
        int64_t period_us = 0;
    };
    LockstepParams params_;
    std::map<std::string, Participant> parts_;
};

}  // namespace stride::common
