// Lockstep clock integrity: the process side (SimClockFilter) and the simulator side
// (LockstepBarrier::checkReport).
#include <gtest/gtest.h>

#include "stride/common/lockstep_barrier.hpp"
#include "stride/common/sim_clock_filter.hpp"

using namespace stride::common;
using Status = SimClockFilter::Status;

namespace {
constexpr int64_t kStepUs = 1000;
constexpr int64_t kSession = 0x1234;
SimClockFilter::Input clockAt(int64_t step, int64_t session = kSession, int64_t step_us = kStepUs) {
    return {step * step_us, step, step_us, session};
}
}  // namespace

TEST(SimClockFilter, FollowsConsecutiveStepsAndRepeats) {
    SimClockFilter f;
    EXPECT_EQ(f.step(clockAt(100)).status, Status::Advance);
    EXPECT_EQ(f.step(clockAt(101)).status, Status::Advance);
    EXPECT_EQ(f.step(clockAt(101)).status, Status::Repeat);
    EXPECT_EQ(f.step(clockAt(102)).status, Status::Advance);
    EXPECT_EQ(f.timeUs(), 102 * kStepUs);
}

TEST(SimClockFilter, ForgedClocksDoNotMoveTime) {
    SimClockFilter f;
    f.step(clockAt(10));
    // The issue-13 probe: one clock with a large time (consistent or not).
    EXPECT_EQ(f.step({8'000'000'000, 11, kStepUs, kSession}).status, Status::Inconsistent);
    EXPECT_EQ(f.step(clockAt(8'000'000)).status, Status::NotNext);
    EXPECT_EQ(f.step(clockAt(9)).status, Status::NotNext);   // backwards
    EXPECT_EQ(f.step(clockAt(12)).status, Status::NotNext);  // a skipped step
    EXPECT_EQ(f.step(clockAt(11, kSession + 1)).status, Status::Foreign);
    EXPECT_EQ(f.step(clockAt(11, kSession, 500)).status, Status::Foreign);
    EXPECT_EQ(f.step({-1000, -1, kStepUs, kSession}).status, Status::Inconsistent);
    EXPECT_EQ(f.step({11000, 11, 0, kSession}).status, Status::Inconsistent);
    EXPECT_EQ(f.step({11000, 11, kStepUs, 0}).status, Status::Inconsistent);
    EXPECT_EQ(f.step({INT64_MAX, INT64_MAX / 2, 2, kSession}).status, Status::Inconsistent);
    EXPECT_EQ(f.timeUs(), 10 * kStepUs);
    // The live simulator goes on as if nothing happened.
    EXPECT_EQ(f.step(clockAt(11)).status, Status::Advance);
    EXPECT_STREQ(SimClockFilter::reason(Status::NotNext), "not_next");
}

TEST(SimClockFilter, LostClocksWithinOnePeriodAreAGapNotAForgery) {
    // A 100 Hz participant: the simulator never runs more than 10 ms ahead of its last answer.
    SimClockFilter f(SimClockFilterParams{5, 10 * kStepUs});
    f.step(clockAt(100));
    EXPECT_EQ(f.step(clockAt(103)).status, Status::Advance);  // 101, 102 lost
    EXPECT_EQ(f.step(clockAt(113)).status, Status::Advance);  // 10 steps on: one period
    EXPECT_EQ(f.step(clockAt(125)).status, Status::NotNext);  // more than a period
    EXPECT_EQ(f.step(clockAt(112)).status, Status::NotNext);  // backwards
    EXPECT_EQ(f.timeUs(), 113 * kStepUs);
}

TEST(SimClockFilter, ResyncsToTheLiveStreamAfterAForgedFirstClock) {
    SimClockFilter f(SimClockFilterParams{5});
    EXPECT_EQ(f.step(clockAt(9'000'000, 0x999)).status, Status::Advance);  // forged, first
    // The live simulator, re-sending a step while it waits, then stepping on.
    for (int64_t k = 50; k < 54; ++k) {
        EXPECT_EQ(f.step(clockAt(k)).status, Status::Foreign) << k;
        EXPECT_EQ(f.step(clockAt(k)).status, Status::Foreign) << k;
    }
    EXPECT_EQ(f.step(clockAt(54)).status, Status::Resync);
    EXPECT_EQ(f.timeUs(), 54 * kStepUs);
    EXPECT_EQ(f.step(clockAt(55)).status, Status::Advance);
    // Scattered forged clocks never make a run.
    for (int k = 0; k < 20; ++k) EXPECT_FALSE(f.step(clockAt(1000 + 7 * k, 0x999)).accepted());
    EXPECT_EQ(f.step(clockAt(56)).status, Status::Advance);
}

TEST(LockstepBarrier, ChecksReportsAsAnswersOfItsParticipants) {
    LockstepBarrier b(LockstepParams{});
    const int64_t t = 5000;
    EXPECT_EQ(b.checkReport("walking_control", -1, -1, 10000, -1), "");  // hello before clocks
    EXPECT_EQ(b.checkReport("walking_control", t, t + 10000, 10000, t), "");
    EXPECT_EQ(b.checkReport("walking_control", t - 1000, t + 9000, 10000, t), "");  // late answer
    EXPECT_EQ(b.checkReport("", t, t + 10000, 10000, t), "no_sender");
    EXPECT_EQ(b.checkReport("walking_control", t, t + 10000, 0, t), "range");
    EXPECT_EQ(b.checkReport("walking_control", t, t + 10000, 20'000'000, t), "range");
    EXPECT_EQ(b.checkReport("walking_control", t + 1000, t + 10000, 10000, t), "not_answer");
    EXPECT_EQ(b.checkReport("walking_control", t, t, 10000, t), "not_answer");
    EXPECT_EQ(b.checkReport("walking_control", t, 9'000'000'000, 10000, t), "not_answer");
    EXPECT_EQ(b.checkReport("walking_control", -5, 100, 10000, t), "not_answer");
    // Once known, a participant keeps its period.
    b.onReport("walking_control", t + 10000, 0, 10000);
    EXPECT_EQ(b.checkReport("walking_control", t, t + 1000, 1000, t), "not_answer");
    EXPECT_EQ(b.checkReport("walking_control", -1, -1, 10000, t), "");  // a respawn's hello
}
