#pragma once
// When a wall-clock loop ticks: on a fixed grid (the default), or on a message ("tick on"), the
// event-driven real-time chain of issue 17: the estimator ticks on each IMU sample, the servo
// driver forwards a new JOINT_CMD at once, so that a sensor sample reaches a servo command within
// about one driver period instead of one period per free-running loop of the chain.
//
// Fixed rate: ticks at the absolute deadlines k·T of the shared grid; a late tick does not burst
// (the next deadline skips to the grid time after the tick's end).
// Tick on a channel: an accepted message of that channel makes a tick due at once (several
// handled before the tick runs make one tick, on the newest data); the rate is the fallback: a
// period without a trigger ticks all the same (so the command guard's timeout and PROC_STATUS
// still run when the trigger stops), and each tick restarts the fallback period.
// Pure bookkeeping: the caller supplies every time stamp (µs of one monotonic clock).

#include <cstdint>
#include <string>

namespace stride::node {

// The loop's trigger, a key of the process's config section (one home: this describe()).
struct TickParams {
    std::string tick_on;  // "" = fixed rate
    template <class V>
    void describe(V& v) {
        v.text("tick_on", tick_on,
               "wall clock: channel whose accepted message ticks the loop at once, rate_hz then "
               "being the fallback rate (\"\" = fixed rate; lockstep always ticks on the grid)");
    }
};

class TickTrigger {
  public:
    TickTrigger(int64_t period_us, bool event_driven)
        : period_us_(period_us), event_driven_(event_driven) {}

    bool eventDriven() const { return event_driven_; }
    // The loop starts at now_us: the first deadline is the next grid time.
    void start(int64_t now_us);
    // A trigger message was accepted at at_us (ignored for a fixed-rate loop).
    void onTrigger(int64_t at_us);
    bool pending() const { return pending_; }
    // The tick is due at now_us: a trigger is pending or the deadline has passed.
    bool due(int64_t now_us) const { return pending_ || now_us >= deadline_us_; }
    // Until when the loop may wait for messages.
    int64_t deadlineUs() const { return deadline_us_; }

    struct Tick {
        int64_t reference_us;  // what the tick is late against: its deadline or its trigger
        bool triggered;        // a trigger (not the deadline) made it due
        bool overrun;          // at least one period late
    };
    // The tick starts at now_us: what it is late against; schedules the next deadline.
    Tick take(int64_t now_us);
    // The tick ended at now_us: a fixed-rate loop behind its grid skips to the next grid time.
    void finished(int64_t now_us);

    int64_t triggeredTicks() const { return triggered_ticks_; }
    int64_t fallbackTicks() const { return fallback_ticks_; }

  private:
    int64_t period_us_;
    bool event_driven_;
    int64_t deadline_us_ = 0;
    bool pending_ = false;
    int64_t trigger_us_ = 0;  // the first trigger since the last tick
    int64_t triggered_ticks_ = 0;
    int64_t fallback_ticks_ = 0;
};

}  // namespace stride::node
