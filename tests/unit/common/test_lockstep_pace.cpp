// The lockstep master's pace and real-time factor (common/lockstep_pace.hpp).
#include <gtest/gtest.h>

#include <cstdint>

#include "stride/common/lockstep_pace.hpp"

using namespace stride::common;

// Without a factor nothing waits; with one, simulated time t is published no earlier than
// reference wall + (t - reference sim) / factor, for every factor and step.
TEST(LockstepPace, HoldsSimulatedTimeToTheFactorTimesTheWallClock) {
    LockstepPace off(0.0);
    for (int64_t t = 0; t < 10000; t += 1000) EXPECT_EQ(off.wakeAtUs(t, 5), -1);
    for (double factor : {0.5, 1.0, 2.0, 10.0}) {
        LockstepPace pace(factor);
        const int64_t wall0 = 1'000'000, sim0 = 40'000;
        EXPECT_EQ(pace.wakeAtUs(sim0, wall0), -1);  // the reference
        for (int64_t step = 1; step <= 20; ++step) {
            const int64_t t = sim0 + 1000 * step;
            const auto due =
                wall0 + static_cast<int64_t>(1000.0 * static_cast<double>(step) / factor);
            // Early: wait until due; at or after it (within the lag): go now.
            EXPECT_EQ(pace.wakeAtUs(t, due - 1), due) << factor << " " << step;
            EXPECT_EQ(pace.wakeAtUs(t, due), -1);
            EXPECT_EQ(pace.wakeAtUs(t, due + LockstepPace::kMaxLagUs), -1);
        }
    }
}

// A run that fell behind by more than kMaxLagUs restarts its reference there instead of
// catching up at full speed.
TEST(LockstepPace, FallingBehindRestartsTheReferenceInsteadOfCatchingUp) {
    LockstepPace pace(1.0);
    EXPECT_EQ(pace.wakeAtUs(0, 0), -1);
    const int64_t late = 1000 + LockstepPace::kMaxLagUs + 1;  // t = 1 ms published this late
    EXPECT_EQ(pace.wakeAtUs(1000, late), -1);
    // The new reference is (1 ms, late): 2 ms is due 1 ms after it, not at once.
    EXPECT_EQ(pace.wakeAtUs(2000, late), late + 1000);
}

// The factor of each full wall second, held between windows, 0 before the first.
TEST(RealTimeFactorMeter, ReportsEachFullWindowsFactor) {
    RealTimeFactorMeter m;
    EXPECT_EQ(m.update(0, 0.0), 0.0);
    EXPECT_EQ(m.update(500'000, 1.0), 0.0);           // half a window
    EXPECT_DOUBLE_EQ(m.update(1'000'000, 2.5), 2.5);  // 2.5 s in 1 s
    EXPECT_DOUBLE_EQ(m.update(1'600'000, 2.6), 2.5);  // held
    EXPECT_DOUBLE_EQ(m.update(3'000'000, 3.5), 0.5);  // 1 s in 2 s
}
