#include "stride/node/node.hpp"

#include <poll.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <stdexcept>

#include <stride/proc_status_t.hpp>
#include <stride/sim_clock_t.hpp>
#include <stride/sim_sync_t.hpp>

#include "stride/common/config.hpp"

namespace stride::node {
namespace {

volatile std::sig_atomic_t g_signal_stop = 0;
void onSignal(int) {
    g_signal_stop = 1;
}

// CPU time of the calling thread: the work a tick costs, without time lost to preemption.
int64_t threadCpuUs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

int64_t realUs() {
    timespec ts{};
    clock_gettime(CLOCK_REALTIME, &ts);
    return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

}  // namespace

int64_t monotonicUs() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<int64_t>(ts.tv_sec) * 1000000 + ts.tv_nsec / 1000;
}

void sleepUntilMonotonicUs(int64_t t_us) {
    const timespec ts{static_cast<time_t>(t_us / 1000000),
                      static_cast<long>((t_us % 1000000) * 1000)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
}

bool allFinite(const double* v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(v[i])) return false;
    }
    return true;
}

Node::Node(NodeOptions options) : Node(std::move(options), nullptr) {}

Node::Node(NodeOptions options, lcm::LCM& shared) : Node(std::move(options), &shared) {}

Node::Node(NodeOptions options, lcm::LCM* shared)
    : opts_(std::move(options)),
      period_us_(static_cast<int64_t>(std::llround(1e6 / opts_.rate_hz))),
      stats_(period_us_),
      trigger_(period_us_, !opts_.tick_on.empty() && opts_.clock == ClockMode::Wall),
      clock_gap_us_(std::max<int64_t>(period_us_, kReplayClockGapUs)),
      clock_filter_(common::SimClockFilterParams{5, clock_gap_us_}),
      channel_filter_(shared == nullptr && opts_.kernel_channel_filter ? udpmPort(opts_.lcm_url)
                                                                       : std::nullopt) {
    if (!(opts_.rate_hz > 0.0) || opts_.rate_hz > 20000.0) {
        throw std::runtime_error(opts_.name + ": rate_hz " + std::to_string(opts_.rate_hz) +
                                 " is out of range (0, 20000]");
    }
    if (!opts_.tick_on.empty() && opts_.clock == ClockMode::Sim) {
        std::fprintf(stderr, "%s: tick_on %s applies to the wall clock; lockstep ticks at %g Hz\n",
                     opts_.name.c_str(), opts_.tick_on.c_str(), opts_.rate_hz);
    }
    if (shared != nullptr) {
        lcm_ = shared;
        if (!lcm_->good()) throw std::runtime_error(opts_.name + ": the shared LCM is not open");
    } else {
        own_lcm_ = std::make_unique<lcm::LCM>(opts_.lcm_url);
        lcm_ = own_lcm_.get();
        if (!lcm_->good()) {
            throw std::runtime_error(
                opts_.name + ": cannot open LCM (url '" + opts_.lcm_url +
                "'). LCM needs a multicast route: run inside `tools/netns/stride-netns` or add "
                "`ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo`.");
        }
    }
    init();
}

void Node::init() {
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    if (opts_.clock == ClockMode::Sim) {
        subscribe<stride::sim_clock_t>("SIM_CLOCK", [this](const stride::sim_clock_t& m) {
            onSimClock({m.utime, m.step, m.step_us, m.session});
            // Hosted: the tick belongs to the handling of its clock message (see node.hpp).
            if (hosted_tick_) serviceSimClock(hosted_tick_);
        });
    }
    if (opts_.realtime) {
        sched_param sp{};
        sp.sched_priority = opts_.realtime_priority;
        if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
            std::fprintf(stderr, "%s: warning: SCHED_FIFO refused (%s); running SCHED_OTHER\n",
                         opts_.name.c_str(), std::strerror(errno));
        }
        if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
            std::fprintf(stderr, "%s: warning: mlockall refused (%s)\n", opts_.name.c_str(),
                         std::strerror(errno));
        }
    }
}

Node::~Node() {
    // A shared LCM outlives this Node: nothing of it may call back into it.
    if (own_lcm_ == nullptr) {
        for (auto* sub : lcm_subs_) lcm_->unsubscribe(sub);
    }
}

void Node::host(std::function<void(int64_t)> tick) {
    if (own_lcm_ != nullptr || opts_.clock != ClockMode::Sim)
        throw std::logic_error(opts_.name + ": host() needs a shared LCM and the sim clock");
    hosted_tick_ = [this, tick = std::move(tick)](int64_t now_us) {
        if (!failure_.empty()) return;
        try {
            tick(now_us);
        } catch (const std::exception& e) {
            failure_ = e.what();
            stop_requested_ = true;
        } catch (...) {
            failure_ = "unknown exception";
            stop_requested_ = true;
        }
    };
    sendSync(-1);  // hello: the clock master waits for it
}

int64_t Node::nowUs() const {
    if (opts_.clock == ClockMode::Sim) return sim_clock_us_ < 0 ? 0 : sim_clock_us_;
    return realUs();
}

void Node::reject(const std::string& channel, const std::string& reason,
                  const std::string& detail) noexcept {
    try {
        const std::string key = channel + "/" + reason;
        counters_.increment(key);
        const int64_t n = counters_.get(key);
        if (n <= 3 || (n & (n - 1)) == 0) {  // first few, then at powers of two
            std::fprintf(stderr, "%s: rejected %s message (%s%s%s), %lld so far\n",
                         opts_.name.c_str(), channel.c_str(), reason.c_str(),
                         detail.empty() ? "" : ": ", detail.c_str(), static_cast<long long>(n));
        }
    } catch (...) {
        // Out of memory while counting: the message is dropped all the same.
    }
}

bool Node::checkNotFuture(const std::string& channel, int64_t utime) {
    if (opts_.clock != ClockMode::Sim || !clock_filter_.locked()) return true;
    // The simulator's next step, plus the clocks this process may have lost.
    if (utime <= sim_clock_us_ + clock_filter_.stepUs() + clock_gap_us_) return true;
    reject(channel, "future");
    return false;
}

bool Node::checkOrder(const std::string& stream, const std::string& channel, int64_t utime) {
    for (auto& [key, last] : last_utime_) {
        if (key == stream) {
            if (utime < last) {
                reject(channel, "out_of_order");
                return false;
            }
            last = utime;
            return true;
        }
    }
    last_utime_.emplace_back(stream, utime);
    return true;
}

void Node::afterSubscribe(const std::string& channel) {
    const std::string said = channel_filter_.afterSubscribe(channel);
    if (!said.empty()) std::fprintf(stderr, "%s: %s\n", opts_.name.c_str(), said.c_str());
}

void Node::drain() {
    while (lcm_->handleTimeout(0) > 0) {
    }
}

void Node::run(const std::function<void(int64_t)>& tick) {
    if (opts_.clock == ClockMode::Sim) {
        runSim(tick);
    } else {
        runWall(tick);
    }
}

bool shouldStop(bool requested) {
    return requested || g_signal_stop != 0;
}

bool Node::stopRequested() const {
    return shouldStop(stop_requested_);
}

void Node::doTick(const std::function<void(int64_t)>& tick, int64_t now_us, int64_t deadline_us) {
    if (window_start_us_ < 0) window_start_us_ = now_us;
    const int64_t start = threadCpuUs();
    tick(now_us);
    const int64_t end = threadCpuUs();
    // Jitter is measured against the deadline in the loop's clock; compute time is the thread's
    // CPU time, so a loaded machine does not inflate it with preemption.
    const int64_t lateness = now_us - deadline_us;
    stats_.recordTick(0, lateness, lateness + (end - start));
    if (last_status_us_ < 0) last_status_us_ = now_us;
    if (now_us - last_status_us_ >= static_cast<int64_t>(opts_.status_period_s * 1e6)) {
        publishStatus(now_us);
        last_status_us_ = now_us;
    }
}

void Node::publishStatus(int64_t now_us) {
    const auto w = stats_.takeWindow(now_us - window_start_us_);
    window_start_us_ = now_us;
    stride::proc_status_t m;
    m.utime = now_us;
    m.process = opts_.name;
    m.pid = static_cast<int32_t>(getpid());
    m.clock = opts_.clock == ClockMode::Sim ? "sim" : "wall";
    m.rate_target_hz = opts_.rate_hz;
    m.rate_achieved_hz = w.rate_achieved_hz;
    m.jitter_p50_us = w.jitter_p50_us;
    m.jitter_p99_us = w.jitter_p99_us;
    m.jitter_max_us = w.jitter_max_us;
    m.compute_mean_us = w.compute_mean_us;
    m.compute_p99_us = w.compute_p99_us;
    m.compute_max_us = w.compute_max_us;
    m.compute_fraction = w.compute_fraction;
    m.ticks = stats_.ticks();
    m.overruns = stats_.overruns();
    m.rejected_total = 0;
    for (const auto& [name, value] : counters_.all()) {
        m.counter_name.push_back(name);
        m.counter_value.push_back(value);
        // Everything counted is a rejected input but failed publishes and the torque
        // saturations of servo_driver ("saturated/<joint>", events of the output, not inputs).
        if (name.find("/publish_failed") == std::string::npos && name.rfind("saturated/", 0) != 0)
            m.rejected_total += value;
    }
    m.num_counters = static_cast<int32_t>(m.counter_name.size());
    m.state = state_;
    lcm_->publish("PROC_STATUS", &m);
}

void Node::onTrigger() {
    trigger_.onTrigger(monotonicUs());
}

void Node::runWall(const std::function<void(int64_t)>& tick) {
    if (trigger_.eventDriven() && !trigger_subscribed_) {
        // A configuration error (exit 2 in guardedMain), not a crash to respawn.
        throw common::ConfigError(opts_.name + ".tick_on: '" + opts_.tick_on +
                                  "' is not a channel this process subscribes to");
    }
    const int fd = lcm_->getFileno();
    trigger_.start(monotonicUs());
    const int64_t real_minus_mono = realUs() - monotonicUs();
    while (!shouldStop(stop_requested_)) {
        // Wait for the deadline or a trigger, handling messages as they arrive.
        for (;;) {
            const int64_t now = monotonicUs();
            if (trigger_.due(now)) break;
            const int64_t left = trigger_.deadlineUs() - now;
            pollfd pfd{fd, POLLIN, 0};
            timespec ts{static_cast<time_t>(left / 1000000),
                        static_cast<long>(left % 1000000) * 1000};
            const int r = ppoll(&pfd, 1, &ts, nullptr);
            if (r > 0 && (pfd.revents & POLLIN)) lcm_->handle();
            if (shouldStop(stop_requested_)) return;
        }
        const int64_t start = monotonicUs();
        const auto t = trigger_.take(start);
        if (t.overrun) stats_.recordOverrun();
        doTick(tick, start + real_minus_mono, t.reference_us + real_minus_mono);
        trigger_.finished(monotonicUs());
    }
}

void Node::onSimClock(const common::SimClockFilter::Input& clock) {
    using Status = common::SimClockFilter::Status;
    const auto out = clock_filter_.step(clock);
    switch (out.status) {
        case Status::Advance:
            sim_clock_us_ = clock.utime;
            sim_clock_pending_ = true;
            return;
        case Status::Repeat:
            sim_clock_repeat_ = true;
            return;
        case Status::Resync:
            // Following another simulator stream (the first clock followed was not the live
            // one): start the schedule and the time stamp order afresh.
            reject("SIM_CLOCK", "resync");
            sim_clock_us_ = clock.utime;
            sim_clock_pending_ = true;
            next_due_us_ = -1;
            last_utime_.clear();
            return;
        default:
            reject("SIM_CLOCK", common::SimClockFilter::reason(out.status));
            return;
    }
}

void Node::sendSync(int64_t clock_utime) {
    stride::sim_sync_t s;
    s.utime = clock_utime;
    s.process = opts_.name;
    s.next_due_utime = next_due_us_;
    s.period_us = period_us_;
    lcm_->publish("SIM_SYNC", &s);
}

void Node::runSim(const std::function<void(int64_t)>& tick) {
    int64_t last_hello = -1;
    while (!shouldStop(stop_requested_)) {
        if (sim_clock_us_ < 0) {
            // Announce ourselves until the first clock arrives, so the simulator waits for us.
            const int64_t now = monotonicUs();
            if (last_hello < 0 || now - last_hello > 200000) {
                sendSync(-1);
                last_hello = now;
            }
        }
        // One message at a time: a tick must run before anything published after its clock.
        lcm_->handleTimeout(50);
        serviceSimClock(tick);
    }
}

void Node::serviceSimClock(const std::function<void(int64_t)>& tick) {
    if (sim_clock_pending_) {
        sim_clock_pending_ = false;
        const int64_t now = sim_clock_us_;
        if (next_due_us_ < 0 || now >= next_due_us_) {
            const int64_t deadline = next_due_us_ < 0 ? now : next_due_us_;
            if (next_due_us_ >= 0 && now - next_due_us_ >= period_us_) stats_.recordOverrun();
            doTick(tick, now, deadline);
            last_sim_tick_us_ = now;
            next_due_us_ = common::nextGridTime(now, period_us_);
            sendSync(now);
        }
    }
    if (sim_clock_repeat_) {
        sim_clock_repeat_ = false;
        sendSync(sim_clock_us_);
    }
}

}  // namespace stride::node
