#include <gtest/gtest.h>

#include "stride/common/counters.hpp"
#include "stride/common/loop_stats.hpp"

using namespace stride::common;

TEST(LoopStats, WindowFigures) {
    LoopStats s(1000);
    for (int i = 0; i < 100; ++i) {
        const int64_t deadline = i * 1000;
        s.recordTick(deadline, deadline + (i == 99 ? 500 : 10), deadline + 200);
    }
    auto r = s.takeWindow(100000);
    EXPECT_DOUBLE_EQ(r.rate_achieved_hz, 1000.0);
    EXPECT_DOUBLE_EQ(r.jitter_p50_us, 10.0);
    EXPECT_DOUBLE_EQ(r.jitter_max_us, 500.0);
    EXPECT_EQ(r.ticks_in_window, 100);
    EXPECT_NEAR(r.compute_fraction, 0.19, 1e-12);  // 190 µs of a 1000 µs period
    EXPECT_EQ(s.takeWindow(1000).ticks_in_window, 0);
    EXPECT_EQ(s.ticks(), 100);
}

TEST(LoopStats, GridAndPercentile) {
    EXPECT_EQ(nextGridTime(0, 5000), 5000);
    EXPECT_EQ(nextGridTime(4999, 5000), 5000);
    EXPECT_EQ(nextGridTime(5000, 5000), 10000);
    EXPECT_EQ(nextGridTime(-1, 5000), 0);
    std::vector<double> v{5, 1, 4, 2, 3};
    EXPECT_DOUBLE_EQ(percentile(v, 50), 3);
    EXPECT_DOUBLE_EQ(percentile(v, 100), 5);
    std::vector<double> empty;
    EXPECT_DOUBLE_EQ(percentile(empty, 50), 0);
}

TEST(Counters, CountAndTotal) {
    Counters c;
    c.increment("IMU/nan");
    c.increment("IMU/nan");
    c.increment("JOINT_CMD/undecodable", 3);
    EXPECT_EQ(c.get("IMU/nan"), 2);
    EXPECT_EQ(c.get("none"), 0);
    EXPECT_EQ(c.total(), 5);
}
