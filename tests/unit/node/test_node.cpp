// Node's input checking, on LCM's in-process memq:// provider (no network needed).

#include <gtest/gtest.h>

#include <stride/imu_t.hpp>
#include <stride/proc_status_t.hpp>
#include <stride/sim_sync_t.hpp>

#include <cmath>
#include <limits>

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
    EXPECT_EQ(n.counters().get("IMU/undecodable"), 1);
    EXPECT_EQ(n.counters().get("IMU/out_of_order"), 1);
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
