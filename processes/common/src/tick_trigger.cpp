#include "stride/node/tick_trigger.hpp"

#include "stride/common/loop_stats.hpp"

namespace stride::node {

void TickTrigger::start(int64_t now_us) {
    deadline_us_ = common::nextGridTime(now_us, period_us_);
    pending_ = false;
}

void TickTrigger::onTrigger(int64_t at_us) {
    if (!event_driven_ || pending_) return;  // the first trigger is what the tick is late against
    pending_ = true;
    trigger_us_ = at_us;
}

TickTrigger::Tick TickTrigger::take(int64_t now_us) {
    Tick t{};
    t.triggered = pending_;
    t.reference_us = pending_ ? trigger_us_ : deadline_us_;
    t.overrun = now_us - t.reference_us >= period_us_;
    pending_ = false;
    if (t.triggered)
        ++triggered_ticks_;
    else
        ++fallback_ticks_;
    // Event-driven: the fallback period restarts at every tick; fixed rate: the next grid time.
    deadline_us_ = event_driven_ ? now_us + period_us_ : deadline_us_ + period_us_;
    return t;
}

void TickTrigger::finished(int64_t now_us) {
    if (!event_driven_ && deadline_us_ <= now_us)
        deadline_us_ = common::nextGridTime(now_us, period_us_);  // skip, don't burst
}

}  // namespace stride::node
