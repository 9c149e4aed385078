#pragma once
// Node: one process's LCM endpoint and fixed-rate loop.
//
// Clock modes
//  - wall: ticks at absolute deadlines on CLOCK_MONOTONIC (clock_nanosleep semantics through
//    ppoll on the LCM socket, so messages are handled while waiting); messages are stamped with
//    CLOCK_REALTIME microseconds.
//    With NodeOptions::tick_on a channel, the loop is event-driven instead (tick_trigger.hpp):
//    an accepted message of that channel ticks it at once, the rate being the fallback.
//  - sim (lockstep): ticks when SIM_CLOCK reaches the next multiple of the period, then answers
//    SIM_SYNC so the simulator may advance. Messages are handled strictly in arrival order and a
//    tick runs as soon as its SIM_CLOCK message is handled, so a tick sees exactly the messages
//    published before that clock message: runs are deterministic.
//
// Inputs are untrusted: subscribe() decodes itself, through stride::lcmtypes::safeDecode (the
// schema's structural check, then the generated decoder), and counts per channel in PROC_STATUS:
//   CHANNEL/malformed     wrong fingerprint, a string or array length that does not fit the
//                         datagram, truncation, trailing bytes (nothing is read past the datagram)
//   CHANNEL/nan, /huge    a float or double that is not finite, or beyond 1e9 in magnitude
//   CHANNEL/<reason>      the subscriber's own validator (range, size, ...)
//   CHANNEL/future        lockstep: stamped later than the simulator's next step
//   CHANNEL/out_of_order  older than the last message of the same sender
//   CHANNEL/exception     the handler threw (caught: nothing unwinds through LCM's C code)
//   SIM_CLOCK/inconsistent, /not_next, /foreign, /resync   lockstep clock integrity
//                         (stride::common::SimClockFilter)
// A rejected message never reaches the handler.
//
// Hosted mode (the fast lockstep runner, processes/fast_runner): several Nodes share one
// lcm::LCM over LCM's in-process provider (memq://) in one thread. The host (the simulator's
// ClockMaster) handles the shared queue one message at a time; a hosted lockstep Node ticks
// inside the handling of its SIM_CLOCK message and answers SIM_SYNC at once, which is the
// multi-process ordering rule (a tick sees exactly the messages published before its clock), so
// the payloads are byte-identical to a multi-process lockstep run. Validators, counters and
// PROC_STATUS are the same code.

#include <lcm/lcm-cpp.hpp>
#include <stride/sim_clock_t.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "stride/common/counters.hpp"
#include "stride/common/loop_stats.hpp"
#include "stride/common/sim_clock_filter.hpp"
#include "stride/lcmtypes/checked.hpp"
#include "stride/node/channel_filter.hpp"
#include "stride/node/tick_trigger.hpp"

namespace stride::node {

enum class ClockMode { Wall, Sim };

struct NodeOptions {
    std::string name;
    double rate_hz = 100.0;
    ClockMode clock = ClockMode::Wall;
    std::string lcm_url;    // empty: LCM_DEFAULT_URL or LCM's default (ttl=0)
    bool realtime = false;  // SCHED_FIFO + mlockall (needs privileges; warns if refused)
    int realtime_priority = 40;
    double status_period_s = 1.0;  // PROC_STATUS period, in the loop's clock
    // Wall clock: tick on each accepted message of this channel, rate_hz the fallback ("": fixed
    // rate). Lockstep keeps the grid (the simulator's barrier waits on it).
    std::string tick_on;
    // udpm://: drop datagrams on channels this Node does not subscribe to in the kernel, before
    // they wake its LCM receive thread (channel_filter.hpp; the order of the rest is unchanged).
    bool kernel_channel_filter = true;
};

// Returns "" when the message is acceptable, else a short reason ("nan", "size", "range", ...).
template <typename Msg>
using Validator = std::function<std::string(const Msg&)>;

class Node {
  public:
    explicit Node(NodeOptions options);
    // Hosted: on `shared` (owned by the host, outliving the Node) instead of an own LCM.
    Node(NodeOptions options, lcm::LCM& shared);
    ~Node();
    Node(const Node&) = delete;
    Node& operator=(const Node&) = delete;

    template <typename Msg>
    void subscribe(const std::string& channel, std::function<void(const Msg&)> handler,
                   Validator<Msg> validate = {});

    template <typename Msg>
    void publish(const std::string& channel, const Msg& msg) {
        if (lcm_->publish(channel, &msg) != 0) counters_.increment(channel + "/publish_failed");
    }

    // Runs tick(now_us) at the configured rate until stop() or SIGINT/SIGTERM. now_us is the
    // loop's time: CLOCK_REALTIME µs (wall) or simulated µs (sim).
    void run(const std::function<void(int64_t now_us)>& tick);
    void stop() { stop_requested_ = true; }
    // Hosted lockstep (clock sim, shared LCM): from now on `tick` runs whenever a handled
    // SIM_CLOCK reaches the next multiple of the period, followed by the SIM_SYNC answer; says
    // hello (SIM_SYNC) now. An exception from `tick` stops this Node (stopRequested(), failure()).
    void host(std::function<void(int64_t now_us)> tick);
    bool hosted() const { return own_lcm_ == nullptr; }
    // Why a hosted tick failed ("" while none did).
    const std::string& failure() const { return failure_; }

    int64_t nowUs() const;
    int64_t periodUs() const { return period_us_; }
    const NodeOptions& options() const { return opts_; }
    common::Counters& counters() { return counters_; }
    // Free-text state reported in PROC_STATUS ("ok", "timeout: holding pose", ...).
    void setState(std::string state) { state_ = std::move(state); }
    lcm::LCM& lcm() { return *lcm_; }
    // Handles every queued message without blocking (for start-up phases outside run()).
    void drain();
    // Handles at most one message, waiting up to timeout_ms; >0 handled, 0 timeout.
    int handleOne(int timeout_ms) { return lcm_->handleTimeout(timeout_ms); }
    // For loops that own their schedule (the simulator is the lockstep clock master): runs one
    // tick with the same timing statistics and PROC_STATUS as run().
    void runTick(const std::function<void(int64_t)>& tick, int64_t now_us, int64_t deadline_us) {
        doTick(tick, now_us, deadline_us);
    }
    // The wall-clock loop's schedule (its tick counts by kind).
    const TickTrigger& trigger() const { return trigger_; }
    // True once SIGINT/SIGTERM arrived or stop() was called.
    bool stopRequested() const;
    // Counts a rejected input and prints the first few occurrences of each kind (with `detail`,
    // what and where, when given).
    void reject(const std::string& channel, const std::string& reason,
                const std::string& detail = "") noexcept;

  private:
    struct SubscriptionBase {
        virtual ~SubscriptionBase() = default;
    };
    template <typename Msg>
    struct Subscription;

    void runWall(const std::function<void(int64_t)>& tick);
    void runSim(const std::function<void(int64_t)>& tick);
    // Lockstep: acts on a clock handled since the last call (tick if due, then SIM_SYNC) and on
    // a re-sent one (SIM_SYNC again).
    void serviceSimClock(const std::function<void(int64_t)>& tick);
    Node(NodeOptions options, lcm::LCM* shared);  // shared == nullptr: an own LCM
    void init();
    void doTick(const std::function<void(int64_t)>& tick, int64_t now_us, int64_t deadline_us);
    void publishStatus(int64_t now_us);
    void onTrigger();
    void onSimClock(const common::SimClockFilter::Input& clock);
    // False (counted as <channel>/future) if, in lockstep, utime is later than the simulator's
    // next step (the simulator publishes step k's sensors just before SIM_CLOCK k) plus the
    // clocks this process may have lost (clock_gap_us_): nothing legitimate is stamped beyond.
    bool checkNotFuture(const std::string& channel, int64_t utime);
    void sendSync(int64_t clock_utime);
    // False (counted as <channel>/out_of_order) if utime is older than the last on `stream`.
    bool checkOrder(const std::string& stream, const std::string& channel, int64_t utime);
    // Around every subscription on an own udpm LCM: the kernel channel filter follows it.
    void beforeSubscribe() { channel_filter_.beforeSubscribe(); }
    void afterSubscribe(const std::string& channel);

    NodeOptions opts_;
    int64_t period_us_;
    std::unique_ptr<lcm::LCM> own_lcm_;  // null when hosted on a shared LCM
    lcm::LCM* lcm_ = nullptr;
    std::vector<std::unique_ptr<SubscriptionBase>> subs_;
    std::vector<lcm::Subscription*> lcm_subs_;  // to unsubscribe from a shared LCM
    std::function<void(int64_t)> hosted_tick_;
    std::string failure_;
    common::Counters counters_;
    common::LoopStats stats_;
    TickTrigger trigger_;
    bool trigger_subscribed_ = false;
    std::string state_ = "ok";
    volatile bool stop_requested_ = false;
    int64_t last_status_us_ = -1;
    int64_t window_start_us_ = -1;
    std::vector<std::pair<std::string, int64_t>> last_utime_;
    // Lockstep state.
    // Lost clocks accepted as a forward gap: live, the simulator never runs more than one period
    // ahead of a participant; a replay (lcm-logplayer) has no barrier and, on a loaded machine,
    // loses more, so half a second. A forged far clock (seconds ahead, or of another session, or
    // inconsistent) is still refused.
    static constexpr int64_t kReplayClockGapUs = 500'000;
    int64_t clock_gap_us_;
    common::SimClockFilter clock_filter_;
    ChannelFilter channel_filter_;    // own udpm LCM only
    int64_t sim_clock_us_ = -1;       // newest SIM_CLOCK accepted
    bool sim_clock_pending_ = false;  // a new clock arrived and has not been acted on
    bool sim_clock_repeat_ = false;   // the simulator re-sent a clock: re-send our SYNC
    int64_t next_due_us_ = -1;
    int64_t last_sim_tick_us_ = -1;
};

template <typename Msg>
struct Node::Subscription : Node::SubscriptionBase {
    Node* node;
    std::string channel;
    std::function<void(const Msg&)> handler;
    Validator<Msg> validate;
    lcm::Subscription* sub = nullptr;
    bool triggers = false;  // the loop's tick_on channel

    // Called from LCM's C code: nothing may leave it.
    void onMessage(const lcm::ReceiveBuffer* rbuf, const std::string&) noexcept {
        try {
            Msg msg;
            const auto st = lcmtypes::safeDecode(rbuf->data, rbuf->data_size, msg);
            if (!st.ok()) {
                node->reject(channel, st.reason, st.detail);
                return;
            }
            if (validate) {
                const std::string why = validate(msg);
                if (!why.empty()) {
                    node->reject(channel, why);
                    return;
                }
            }
            // The lockstep clock is judged by its own filter (onSimClock), not by its stamp.
            if constexpr (requires { msg.utime; } && !std::is_same_v<Msg, stride::sim_clock_t>) {
                if (!node->checkNotFuture(channel, msg.utime)) return;
                // Time stamps are ordered per sender: on a channel every process writes
                // (SIM_SYNC, PROC_STATUS) one process's late hello is not out of order against
                // another's answer.
                std::string stream = channel;
                if constexpr (requires { msg.process; }) stream += "/" + msg.process;
                if (!node->checkOrder(stream, channel, msg.utime)) return;
            }
            handler(msg);
            if (triggers) node->onTrigger();
        } catch (const std::exception& e) {
            node->reject(channel, "exception", e.what());
        } catch (...) {
            node->reject(channel, "exception", "unknown exception");
        }
    }
};

template <typename Msg>
void Node::subscribe(const std::string& channel, std::function<void(const Msg&)> handler,
                     Validator<Msg> validate) {
    lcmtypes::checkedFingerprint<Msg>();  // a type missing from the schema fails here
    auto s = std::make_unique<Subscription<Msg>>();
    s->node = this;
    s->channel = channel;
    s->handler = std::move(handler);
    s->validate = std::move(validate);
    s->triggers = trigger_.eventDriven() && channel == opts_.tick_on;
    trigger_subscribed_ = trigger_subscribed_ || s->triggers;
    beforeSubscribe();
    s->sub = lcm_->subscribe(channel, &Subscription<Msg>::onMessage, s.get());
    afterSubscribe(channel);
    // Latest-state loops: keep every queued message so none is lost between ticks.
    s->sub->setQueueCapacity(0);
    lcm_subs_.push_back(s->sub);
    subs_.push_back(std::move(s));
}

// CLOCK_MONOTONIC in µs, and an absolute sleep on it (the wall-clock pacing of a clock master or a
// runner; the node's own loop waits in its poll).
int64_t monotonicUs();
void sleepUntilMonotonicUs(int64_t t_us);

// Validation helpers shared by the processes.
bool allFinite(const double* v, std::size_t n);
template <typename Vec>
bool allFinite(const Vec& v) {
    return allFinite(v.data(), v.size());
}

}  // namespace stride::node
