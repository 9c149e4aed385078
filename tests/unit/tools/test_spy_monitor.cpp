// ChannelMonitor statistics on synthetic arrival times (no network).
#include <gtest/gtest.h>

#include <stride/imu_t.hpp>

#include "stride/lcmschema/schema.hpp"
#include "stride/spy/monitor.hpp"

namespace {

const stride::lcmschema::Schema& schema() {
    static const auto s = stride::lcmschema::Schema::loadDirectory(STRIDE_LCM_SCHEMA_DIR);
    return s;
}

std::vector<uint8_t> imuBytes() {
    stride::imu_t m{};
    std::vector<uint8_t> b(m.getEncodedSize());
    m.encode(b.data(), 0, static_cast<int>(b.size()));
    return b;
}

}  // namespace

TEST(SpyMonitor, RateJitterBandwidthAndType) {
    stride::spy::ChannelMonitor mon(&schema(), 2.0);
    const auto b = imuBytes();
    // 100 Hz with alternating 9 / 11 ms periods: mean 10 ms, std 1 ms, max 11 ms.
    int64_t t = 1'000'000;
    for (int i = 0; i < 101; ++i) {
        mon.onMessage("IMU", t, b.data(), b.size());
        t += (i % 2 == 0) ? 9000 : 11000;
    }
    const auto rows = mon.totalRows(t);
    ASSERT_EQ(rows.size(), 1u);
    const auto& r = rows[0];
    EXPECT_EQ(r.channel, "IMU");
    EXPECT_EQ(r.type, "stride.imu_t");
    EXPECT_EQ(r.count, 101);
    EXPECT_NEAR(r.rate_hz, 100.0, 1e-9);
    EXPECT_NEAR(r.period_mean_ms, 10.0, 1e-9);
    EXPECT_NEAR(r.period_std_ms, 1.0, 0.01);
    EXPECT_NEAR(r.period_max_ms, 11.0, 1e-9);
    EXPECT_NEAR(r.bytes_per_s, 100.0 * static_cast<double>(b.size()), 1e-6);
    EXPECT_EQ(r.last_size, static_cast<int64_t>(b.size()));
    EXPECT_EQ(mon.lastMessage("IMU"), b);
}

TEST(SpyMonitor, WindowForgetsOldTraffic) {
    stride::spy::ChannelMonitor mon(&schema(), 1.0);
    const auto b = imuBytes();
    int64_t t = 0;
    for (int i = 0; i < 200; ++i, t += 20000) mon.onMessage("A", t, b.data(), b.size());  // 50 Hz
    for (int i = 0; i < 200; ++i, t += 5000) mon.onMessage("A", t, b.data(), b.size());   // 200 Hz
    const auto w = mon.windowRows(t);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NEAR(w[0].rate_hz, 200.0, 1.0);
    EXPECT_NEAR(w[0].period_max_ms, 5.0, 1e-9);
    // Silent for longer than the window: no messages in it.
    const auto later = mon.windowRows(t + 5'000'000);
    EXPECT_EQ(later[0].count, 0);
    EXPECT_EQ(later[0].rate_hz, 0.0);
    EXPECT_NEAR(later[0].age_s, 5.005, 1e-6);
}

TEST(SpyMonitor, UnknownTypesShowTheirFingerprint) {
    stride::spy::ChannelMonitor mon(&schema(), 1.0);
    const uint8_t junk[] = {0xde, 0xad, 0xbe, 0xef, 0, 0, 0, 1, 5};
    mon.onMessage("X", 0, junk, sizeof junk);
    mon.onMessage("Y", 0, junk, 3);
    const auto rows = mon.totalRows(0);
    EXPECT_EQ(rows[0].type, "?0xdeadbeef00000001");
    EXPECT_EQ(rows[1].type, "?short");
    stride::spy::ChannelMonitor no_schema(nullptr, 1.0);
    const auto b = imuBytes();
    no_schema.onMessage("IMU", 0, b.data(), b.size());
    EXPECT_EQ(no_schema.totalRows(0)[0].type.substr(0, 3), "?0x");
}
