// Node's input checking, on LCM's in-process memq:// provider (no network needed).

#include <gtest/gtest.h>

#include <stride/imu_t.hpp>
#include <stride/joint_state_t.hpp>
#include <stride/proc_status_t.hpp>
#include <stride/sim_clock_t.hpp>
#include <stride/sim_sync_t.hpp>

#include <cmath>
#include <limits>

#include "stride/node/group_clock.hpp"
#include "stride/node/node.hpp"
#include "stride/node/robot_info.hpp"

using namespace stride;

namespace {
node::NodeOptions memqOptions() {
    node::NodeOptions o;
    o.name = "test";
    o.rate_hz = 100;
    o.lcm_url = "memq://";
    return o;
}
}  // namespace

TEST(Node, RejectsUndecodableInvalidAndOutOfOrderMessages) {
    node::Node n(memqOptions());
    int delivered = 0;
    n.subscribe<imu_t>(
        "IMU", [&](const imu_t&) { ++delivered; },
        [](const imu_t& m) -> std::string {
            return node::allFinite(m.gyro_rad_s, 3) ? "" : "nan";
        });
    imu_t ok{};
    ok.utime = 10;
    n.publish("IMU", ok);
    imu_t nan = ok;
    nan.utime = 11;
    nan.gyro_rad_s[1] = std::numeric_limits<double>::quiet_NaN();
    n.publish("IMU", nan);
    const uint8_t junk[5] = {1, 2, 3, 4, 5};
    n.lcm().publish("IMU", junk, sizeof(junk));
    imu_t old = ok;
    old.utime = 5;  // older than the last accepted
    n.publish("IMU", old);
    imu_t newer = ok;
    newer.utime = 20;
    n.publish("IMU", newer);
    n.drain();
    EXPECT_EQ(delivered, 2);
    EXPECT_EQ(n.counters().get("IMU/nan"), 1);
    EXPECT_EQ(n.counters().get("IMU/malformed"), 1);
    EXPECT_EQ(n.counters().get("IMU/out_of_order"), 1);
}

TEST(Node, MalformedLengthsAreCountedNeverDecodedNorThrown) {
    // The decode crashes of issue 13, through a real subscription: each is counted as
    // JOINT_STATE/malformed and the handler never runs; nothing escapes into LCM.
    node::Node n(memqOptions());
    int delivered = 0;
    n.subscribe<joint_state_t>("JOINT_STATE", [&](const joint_state_t&) { ++delivered; });
    joint_state_t m{};
    m.utime = 1;
    m.num_joints = 2;
    m.name = {"a", "b"};
    m.position_rad = m.velocity_rad_s = m.torque_nm = m.command_torque_nm = {0.0, 0.0};
    m.torque_saturated = {false, false};
    std::vector<uint8_t> good(m.getEncodedSize());
    m.encode(good.data(), 0, static_cast<int>(good.size()));
    auto put32 = [](std::vector<uint8_t>& b, std::size_t at, uint32_t v) {
        for (int i = 0; i < 4; ++i) b[at + i] = static_cast<uint8_t>(v >> (24 - 8 * i));
    };
    // num_joints at byte 16, name[0]'s length at 20.
    const std::vector<std::pair<std::size_t, uint32_t>> cases = {
        {20, 0},           {20, 0xffffffffu}, {20, 0x7fffffffu}, {20, 1}, {20, 3},
        {16, 0xffffffffu}, {16, 0x7fffffffu}, {16, 1},           {16, 3}};
    for (const auto& [at, v] : cases) {
        auto b = good;
        put32(b, at, v);
        n.lcm().publish("JOINT_STATE", b.data(), static_cast<unsigned>(b.size()));
    }
    auto longer = good;
    longer.push_back(0);
    n.lcm().publish("JOINT_STATE", longer.data(), static_cast<unsigned>(longer.size()));
    n.lcm().publish("JOINT_STATE", good.data(), static_cast<unsigned>(good.size()));
    n.drain();
    EXPECT_EQ(delivered, 1);
    EXPECT_EQ(n.counters().get("JOINT_STATE/malformed"), static_cast<int64_t>(cases.size()) + 1);
}

TEST(Node, NumbersAreCheckedOnEveryFieldAndHandlerExceptionsAreCaught) {
    node::Node n(memqOptions());
    int delivered = 0;
    // No validator: the built-in check still refuses NaN and huge values in any field.
    n.subscribe<imu_t>("IMU", [&](const imu_t& m) {
        ++delivered;
        if (m.seq == 7) throw std::runtime_error("handler bug");
    });
    imu_t m{};
    m.utime = 1;
    m.temperature_c = std::numeric_limits<double>::infinity();
    n.publish("IMU", m);
    m.temperature_c = 1e300;
    n.publish("IMU", m);
    m.temperature_c = 30.0;
    m.seq = 7;
    n.publish("IMU", m);
    m.seq = 8;
    n.publish("IMU", m);
    n.drain();
    EXPECT_EQ(n.counters().get("IMU/nan"), 1);
    EXPECT_EQ(n.counters().get("IMU/huge"), 1);
    EXPECT_EQ(n.counters().get("IMU/exception"), 1);
    EXPECT_EQ(delivered, 2);
}

TEST(Node, LockstepClockOnlyMovesByTheSimulatorsNextStep) {
    auto o = memqOptions();
    o.clock = node::ClockMode::Sim;
    node::Node n(o);
    int imu = 0;
    n.subscribe<imu_t>("IMU", [&](const imu_t&) { ++imu; });
    auto clock = [&](int64_t step, int64_t utime, int64_t session = 77) {
        sim_clock_t c{};
        c.step = step;
        c.utime = utime;
        c.step_us = 1000;
        c.session = session;
        c.lockstep = true;
        n.publish("SIM_CLOCK", c);
        n.drain();
    };
    for (int64_t k = 0; k <= 3; ++k) clock(k, k * 1000);
    EXPECT_EQ(n.nowUs(), 3000);
    clock(8000, 8'000'000);  // the forged clock of issue 13: a large time
    clock(4, 9'000'000);     // the next step, but not its time
    clock(4, 4000, 78);      // another sender
    EXPECT_EQ(n.nowUs(), 3000);
    EXPECT_EQ(n.counters().get("SIM_CLOCK/not_next"), 1);
    EXPECT_EQ(n.counters().get("SIM_CLOCK/inconsistent"), 1);
    EXPECT_EQ(n.counters().get("SIM_CLOCK/foreign"), 1);
    clock(4, 4000);
    EXPECT_EQ(n.nowUs(), 4000);
    // Stamped up to the simulator's next step: accepted (its sensors come before its clock);
    // beyond: refused as from the future, and the channel's order is not poisoned by it.
    imu_t m{};
    m.utime = 5000;
    n.publish("IMU", m);
    m.utime = 9'000'000;
    n.publish("IMU", m);
    m.utime = 5000;
    n.publish("IMU", m);
    n.drain();
    EXPECT_EQ(imu, 2);
    EXPECT_EQ(n.counters().get("IMU/future"), 1);
}

TEST(Node, OrdersTimeStampsPerSenderOnSharedChannels) {
    // SIM_SYNC: a participant's hello (utime -1) after another's answer to t = 0 is in order;
    // the same sender going back in time is not.
    node::Node n(memqOptions());
    int delivered = 0;
    n.subscribe<sim_sync_t>("SIM_SYNC", [&](const sim_sync_t&) { ++delivered; });
    auto sync = [&](const char* process, int64_t utime) {
        sim_sync_t m{};
        m.utime = utime;
        m.process = process;
        n.publish("SIM_SYNC", m);
    };
    sync("walking_control", 0);
    sync("scenario", -1);
    sync("scenario", 0);
    sync("walking_control", -1);
    n.drain();
    EXPECT_EQ(delivered, 3);
    EXPECT_EQ(n.counters().get("SIM_SYNC/out_of_order"), 1);
}

TEST(Node, PublishesStatusOncePerPeriodOfItsClock) {
    node::Node n(memqOptions());
    std::vector<proc_status_t> status;
    n.subscribe<proc_status_t>("PROC_STATUS", [&](const proc_status_t& s) { status.push_back(s); });
    // Drive ticks by hand at 100 Hz of a simulated clock: 2.5 s -> two reports.
    for (int k = 0; k <= 250; ++k) {
        const int64_t t = k * 10000;
        n.runTick([](int64_t) {}, t, t);
    }
    n.drain();
    ASSERT_EQ(status.size(), 2u);
    EXPECT_EQ(status[0].process, "test");
    EXPECT_NEAR(status[0].rate_achieved_hz, 100.0, 1.0);
    EXPECT_EQ(status[1].ticks, 201);
    EXPECT_DOUBLE_EQ(status[0].jitter_max_us, 0.0);
}

TEST(Node, RateOutOfRangeIsRefused) {
    auto o = memqOptions();
    o.rate_hz = 0;
    EXPECT_THROW(node::Node n(o), std::runtime_error);
}

TEST(RobotInfo, LoadsJointOrderLimitsAndHaltPose) {
    const auto info = node::loadRobotInfo(std::string(STRIDE_SOURCE_DIR) + "/config/robots/kid");
    ASSERT_EQ(info.joint_names.size(), 18u);
    EXPECT_EQ(info.joint_names[3], "left_knee_pitch");
    ASSERT_EQ(info.limits.size(), 18u);
    EXPECT_LT(info.limits[3].lower_rad, info.limits[3].upper_rad);
    ASSERT_EQ(info.halt_positions_rad.size(), 18u);
    for (double c : info.halt_compliance) {
        EXPECT_GT(c, 0.0);
        EXPECT_LE(c, 1.0);
    }
    EXPECT_THROW(node::loadRobotInfo("/nonexistent"), common::ConfigError);
}

TEST(GroupClock, StampsInTheGroupsSimulatedTimeWhileItsClockIsHeardElseWallTime) {
    // A one-shot tool joining a lockstep group must stamp in simulated time (the processes refuse
    // later stamps as CHANNEL/future); without a SIM_CLOCK it is a wall-clock group.
    lcm::LCM lcm("memq://");
    ASSERT_TRUE(lcm.good());
    {
        node::GroupClock wall(lcm, 0);
        EXPECT_FALSE(wall.lockstep());
        EXPECT_GT(wall.nowUs(), 1'600'000'000'000'000);  // CLOCK_REALTIME µs, after 2020
    }
    node::GroupClock clock(lcm, 0);
    sim_clock_t c{};
    c.utime = 5'000;
    c.step = 5;
    c.step_us = 1'000;
    c.session = 7;
    c.lockstep = true;
    lcm.publish("SIM_CLOCK", &c);
    EXPECT_EQ(clock.nowUs(), 5'000);
    EXPECT_TRUE(clock.lockstep());
    // Never backwards, and a malformed clock is ignored.
    c.utime = 4'000;
    lcm.publish("SIM_CLOCK", &c);
    const uint8_t junk[3] = {1, 2, 3};
    lcm.publish("SIM_CLOCK", junk, sizeof junk);
    EXPECT_EQ(clock.nowUs(), 5'000);
    c.utime = 6'000;
    lcm.publish("SIM_CLOCK", &c);
    EXPECT_EQ(clock.nowUs(), 6'000);
}

// Hosted mode (the fast lockstep runner): two Nodes on one shared memq:// LCM. Each ticks inside
// the handling of its SIM_CLOCK — after what was published before that clock, before what was
// published after it — and answers SIM_SYNC at once; a Node due later (the 500 Hz one at odd
// steps) neither ticks nor answers.
TEST(HostedNode, TicksInsideItsClockAndSeesExactlyWhatWasPublishedBefore) {
    lcm::LCM lcm("memq://");
    ASSERT_TRUE(lcm.good());
    std::vector<std::string> events;
    auto options = [](const std::string& name, double rate_hz) {
        node::NodeOptions o;
        o.name = name;
        o.rate_hz = rate_hz;
        o.clock = node::ClockMode::Sim;
        return o;
    };
    std::vector<sim_sync_t> syncs;
    struct SyncSink {
        std::vector<sim_sync_t>* out;
        void on(const lcm::ReceiveBuffer*, const std::string&, const sim_sync_t* m) {
            out->push_back(*m);
        }
    } sink{&syncs};
    lcm.subscribe("SIM_SYNC", &SyncSink::on, &sink);
    node::Node fast_node(options("a", 1000), lcm), slow_node(options("b", 500), lcm);
    for (node::Node* n : {&fast_node, &slow_node}) {
        const std::string name = n->options().name;
        n->subscribe<imu_t>("IMU", [&events, name](const imu_t& m) {
            events.push_back(name + " imu " + std::to_string(m.utime));
        });
        n->host([&events, name](int64_t now_us) {
            events.push_back(name + " tick " + std::to_string(now_us));
        });
    }
    auto drain = [&] {
        while (lcm.handleTimeout(0) > 0) {
        }
    };
    drain();  // the hellos
    ASSERT_EQ(syncs.size(), 2u);
    EXPECT_EQ(syncs[0].next_due_utime, -1);
    syncs.clear();
    for (int64_t k = 0; k < 2; ++k) {
        imu_t imu{};
        imu.utime = k * 1000;
        lcm.publish("IMU", &imu);
        sim_clock_t c{};
        c.utime = k * 1000;
        c.step = k;
        c.step_us = 1000;
        c.session = 7;
        c.lockstep = true;
        lcm.publish("SIM_CLOCK", &c);
        imu.utime = k * 1000 + 1;  // after the clock: the next tick's input
        lcm.publish("IMU", &imu);
        drain();
    }
    const std::vector<std::string> expected = {
        "a imu 0",    "b imu 0",    "a tick 0",    "b tick 0",   "a imu 1",   "b imu 1",
        "a imu 1000", "b imu 1000", "a tick 1000", "a imu 1001", "b imu 1001"};
    EXPECT_EQ(events, expected);
    // Answers: a and b at 0, only a at 1000 (b's next tick is at 2000).
    ASSERT_EQ(syncs.size(), 3u);
    EXPECT_EQ(syncs[0].process, "a");
    EXPECT_EQ(syncs[0].next_due_utime, 1000);
    EXPECT_EQ(syncs[1].process, "b");
    EXPECT_EQ(syncs[1].next_due_utime, 2000);
    EXPECT_EQ(syncs[2].process, "a");
    EXPECT_EQ(syncs[2].utime, 1000);
}

// An exception from a hosted tick stops that Node with the reason; nothing unwinds through LCM.
TEST(HostedNode, AFailingTickStopsItsNodeWithTheReason) {
    lcm::LCM lcm("memq://");
    node::NodeOptions o;
    o.name = "failing";
    o.rate_hz = 1000;
    o.clock = node::ClockMode::Sim;
    node::Node n(o, lcm);
    n.host([](int64_t) { throw std::runtime_error("boom"); });
    sim_clock_t c{};
    c.step_us = 1000;
    c.session = 3;
    c.lockstep = true;
    lcm.publish("SIM_CLOCK", &c);
    while (lcm.handleTimeout(0) > 0) {
    }
    EXPECT_TRUE(n.stopRequested());
    EXPECT_EQ(n.failure(), "boom");
}
