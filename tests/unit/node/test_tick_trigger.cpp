// The loop's schedule: fixed grid or tick on a channel (tick_trigger.hpp), and the Node running it
// on LCM's memq:// provider.

#include <gtest/gtest.h>

#include <stride/imu_t.hpp>

#include <vector>

#include "stride/common/config.hpp"
#include "stride/common/params.hpp"
#include "stride/node/node.hpp"
#include "stride/node/options.hpp"
#include "stride/node/tick_trigger.hpp"

using namespace stride;

TEST(TickTrigger, FixedRateTicksOnTheGridIgnoresTriggersAndSkipsMissedDeadlines) {
    node::TickTrigger t(1000, false);
    t.start(2500);
    EXPECT_EQ(t.deadlineUs(), 3000);
    t.onTrigger(2600);  // a fixed-rate loop has no trigger
    EXPECT_FALSE(t.pending());
    EXPECT_FALSE(t.due(2999));
    EXPECT_TRUE(t.due(3000));
    auto k = t.take(3040);
    EXPECT_EQ(k.reference_us, 3000);  // late by 40 µs against its deadline
    EXPECT_FALSE(k.triggered);
    EXPECT_FALSE(k.overrun);
    t.finished(3100);
    EXPECT_EQ(t.deadlineUs(), 4000);  // the grid, not the start + period
    // A tick 2.5 periods late is an overrun, and the missed deadlines are skipped, not burst.
    k = t.take(6500);
    EXPECT_EQ(k.reference_us, 4000);
    EXPECT_TRUE(k.overrun);
    t.finished(6600);
    EXPECT_EQ(t.deadlineUs(), 7000);
    EXPECT_EQ(t.triggeredTicks(), 0);
    EXPECT_EQ(t.fallbackTicks(), 2);
}

TEST(TickTrigger, EventDrivenTicksAtOnceOnTheFirstTriggerAndFallsBackAfterAQuietPeriod) {
    node::TickTrigger t(1000, true);
    t.start(0);
    EXPECT_FALSE(t.due(10));
    t.onTrigger(120);
    t.onTrigger(180);  // handled before the tick ran: one tick, late against the first
    EXPECT_TRUE(t.due(130));
    auto k = t.take(200);
    EXPECT_TRUE(k.triggered);
    EXPECT_EQ(k.reference_us, 120);
    EXPECT_FALSE(t.pending());
    // The fallback period restarts at the tick: quiet until 1200, then a tick all the same.
    EXPECT_EQ(t.deadlineUs(), 1200);
    EXPECT_FALSE(t.due(1199));
    EXPECT_TRUE(t.due(1200));
    k = t.take(1210);
    EXPECT_FALSE(k.triggered);
    EXPECT_EQ(k.reference_us, 1200);
    t.finished(5000);  // event-driven: the deadline is not moved to the grid
    EXPECT_EQ(t.deadlineUs(), 2210);
    // Triggers faster than the fallback rate each tick.
    for (int i = 0; i < 5; ++i) {
        t.onTrigger(1300 + 100 * i);
        k = t.take(1310 + 100 * i);
        EXPECT_TRUE(k.triggered);
        EXPECT_EQ(k.reference_us, 1300 + 100 * i);
    }
    EXPECT_EQ(t.triggeredTicks(), 6);
    EXPECT_EQ(t.fallbackTicks(), 1);
}

TEST(TickTrigger, ATriggerWaitingAPeriodIsAnOverrun) {
    node::TickTrigger t(1000, true);
    t.start(0);
    t.onTrigger(100);
    EXPECT_FALSE(t.take(1099).overrun);
    t.onTrigger(2000);
    EXPECT_TRUE(t.take(3000).overrun);
}

TEST(TickParams, TickOnIsReadFromTheProcessSectionAndDefaultsToFixedRate) {
    const auto table = common::paramTable<node::TickParams>();
    ASSERT_EQ(table.size(), 1u);
    EXPECT_EQ(table[0].name, "tick_on");
    EXPECT_EQ(table[0].default_value, "");
    node::ProcessArgs args;
    const auto fixed =
        node::nodeOptions("servo_driver", args, common::Config::fromString("rate_hz: 1000\n"));
    EXPECT_TRUE(fixed.tick_on.empty());
    const auto event = node::nodeOptions(
        "servo_driver", args, common::Config::fromString("rate_hz: 1000\ntick_on: JOINT_CMD\n"));
    EXPECT_EQ(event.tick_on, "JOINT_CMD");
}

namespace {
node::NodeOptions wallOptions(double rate_hz, const std::string& tick_on) {
    node::NodeOptions o;
    o.name = "test";
    o.rate_hz = rate_hz;
    o.lcm_url = "memq://";
    o.tick_on = tick_on;
    return o;
}
}  // namespace

// Each accepted IMU message ticks the loop, a rejected one does not; with a fallback period of
// 10 s the ticks can only have been triggered (they are counted by kind, nothing is timed).
TEST(Node, TickOnAChannelTicksOnEachAcceptedMessage) {
    node::Node n(wallOptions(0.1, "IMU"));
    std::vector<int64_t> seen_at_tick;
    int64_t last_imu = -1;
    n.subscribe<imu_t>(
        "IMU", [&](const imu_t& m) { last_imu = m.utime; },
        [](const imu_t& m) -> std::string { return m.temperature_c > 100.0 ? "range" : ""; });
    imu_t m{};
    for (int i = 1; i <= 4; ++i) {
        m.utime = i;
        m.temperature_c = i == 2 ? 200.0 : 20.0;  // the second is rejected
        n.publish("IMU", m);
    }
    n.run([&](int64_t) {
        seen_at_tick.push_back(last_imu);
        if (seen_at_tick.size() == 3) n.stop();
    });
    EXPECT_EQ(seen_at_tick, (std::vector<int64_t>{1, 3, 4}));
    EXPECT_EQ(n.trigger().triggeredTicks(), 3);
    EXPECT_EQ(n.trigger().fallbackTicks(), 0);
    EXPECT_EQ(n.counters().get("IMU/range"), 1);
}

TEST(Node, TickOnAChannelNotSubscribedIsRefused) {
    node::Node n(wallOptions(100, "JOINT_CMD"));
    n.subscribe<imu_t>("IMU", [](const imu_t&) {});
    EXPECT_THROW(n.run([](int64_t) {}), common::ConfigError);  // exit 2, not respawned
}

TEST(Node, FixedRateIgnoresMessagesForItsSchedule) {
    node::Node n(wallOptions(1000, ""));
    n.subscribe<imu_t>("IMU", [](const imu_t&) {});
    imu_t m{};
    m.utime = 1;
    n.publish("IMU", m);
    int ticks = 0;
    n.run([&](int64_t) {
        if (++ticks == 3) n.stop();
    });
    EXPECT_EQ(n.trigger().triggeredTicks(), 0);
    EXPECT_EQ(n.trigger().fallbackTicks(), 3);
}
