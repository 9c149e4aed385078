// StepPlanFollower: phase-rate change and rate-limited step offset from STEP_PLAN.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "stride/planning/step_plan_follower.hpp"

namespace sp = stride::planning;

namespace {

sp::StepPlanInput plan(stride::common::Side stance, double time_to_touchdown_s,
                       Eigen::Vector2d landing, Eigen::Vector2d nominal) {
    sp::StepPlanInput in;
    in.step.valid = true;
    in.step.stance = stance;
    in.step.time_to_touchdown_s = time_to_touchdown_s;
    in.step.landing_m = landing;
    in.nominal_landing_m = nominal;
    return in;
}
}  // namespace

TEST(StepPlanFollower, NominalPlanLeavesTheGaitAlone) {
    sp::StepPlanFollowerParams p;  // nominal 2 steps/s
    sp::StepPlanFollower f(p);
    // Right support (mu in [0, pi)), a quarter of the step done: 0.375 s to touchdown at 2 /s.
    const Eigen::Vector2d nominal(0.05, 0.15);
    const auto& o = f.update(0.005, plan(stride::common::Side::kRight, 0.375, nominal, nominal),
                             0.25 * std::numbers::pi, true);
    EXPECT_TRUE(o.following);
    EXPECT_NEAR(o.frequency_delta_steps_s, 0.0, 1e-12);
    EXPECT_EQ(o.step_offset, Eigen::Vector2d::Zero());
}

TEST(StepPlanFollower, EarlierTouchdownSpeedsUpAndTheOffsetSlews) {
    sp::StepPlanFollowerParams p;
    p.max_offset_rate_per_s = 4.0;
    sp::StepPlanFollower f(p);
    const Eigen::Vector2d nominal(0.05, 0.15);
    // Half the step left (pi/2 of phase) in 0.125 s instead of 0.25 s: 4 steps/s.
    const auto in = plan(stride::common::Side::kRight, 0.125, Eigen::Vector2d(0.09, 0.15), nominal);
    const auto& o = f.update(0.005, in, 0.5 * std::numbers::pi, true);
    EXPECT_NEAR(o.frequency_delta_steps_s, 2.0, 1e-9);
    // Target offset +0.4 (4 cm / 0.1 m per unit): 0.02 per 5 ms cycle.
    EXPECT_NEAR(o.step_offset.x(), 0.02, 1e-12);
    for (int i = 0; i < 100; ++i) f.update(0.005, in, 0.5 * std::numbers::pi, true);
    EXPECT_NEAR(f.output().step_offset.x(), 0.4, 1e-12);
    EXPECT_NEAR(f.output().step_offset.y(), 0.0, 1e-12);
}

TEST(StepPlanFollower, StaleInvalidOrMismatchedPlansFadeOut) {
    sp::StepPlanFollowerParams p;
    sp::StepPlanFollower f(p);
    const Eigen::Vector2d nominal(0.05, 0.15);
    auto in = plan(stride::common::Side::kRight, 0.2, Eigen::Vector2d(0.10, 0.15), nominal);
    for (int i = 0; i < 200; ++i) f.update(0.005, in, 0.3, true);
    ASSERT_NEAR(f.output().step_offset.x(), 0.5, 1e-12);
    // Left stance in the plan while the phase is in right support: not followed.
    auto mismatch = in;
    mismatch.step.stance = stride::common::Side::kLeft;
    f.update(0.005, mismatch, 0.3, true);
    EXPECT_FALSE(f.output().following);
    EXPECT_EQ(f.output().status, sp::GaitCouplingStatus::kSupportMismatch);
    EXPECT_EQ(f.output().frequency_delta_steps_s, 0.0);
    EXPECT_NEAR(f.output().step_offset.x(), 0.48, 1e-12);  // fading at the slew rate
    auto stale = in;
    stale.step.plan_age_s = 1.0;
    for (int i = 0; i < 200; ++i) f.update(0.005, stale, 0.3, true);
    EXPECT_EQ(f.output().step_offset, Eigen::Vector2d::Zero());
    // Not walking: not followed either.
    f.update(0.005, in, 0.3, false);
    EXPECT_FALSE(f.output().following);
}

TEST(StepPlanFollower, PlanTimingSupersedesTheTimingFeedbackOnlyWhileFollowed) {
    sp::StepPlanFollowerParams p;
    sp::StepPlanFollower f(p);
    const Eigen::Vector2d nominal(0.05, 0.15);
    const double feedback_delta = 0.3;
    // Nothing followed yet: the timing feedback alone.
    EXPECT_NEAR(f.phaseRateDelta(feedback_delta), feedback_delta, 1e-12);
    // Followed (4 steps/s planned, +2): the plan alone.
    f.update(0.005, plan(stride::common::Side::kRight, 0.125, nominal, nominal),
             0.5 * std::numbers::pi, true);
    ASSERT_TRUE(f.output().following);
    EXPECT_NEAR(f.phaseRateDelta(feedback_delta), 2.0, 1e-9);
    // Stale: not followed, the feedback takes over again.
    auto stale = plan(stride::common::Side::kRight, 0.125, nominal, nominal);
    stale.step.plan_age_s = 1.0;
    f.update(0.005, stale, 0.5 * std::numbers::pi, true);
    ASSERT_FALSE(f.output().following);
    EXPECT_NEAR(f.phaseRateDelta(feedback_delta),
                feedback_delta + f.output().frequency_delta_steps_s, 1e-12);
    // Without supersession the two add; with the plan's timing off the feedback is kept.
    p.supersedes_timing_feedback = false;
    sp::StepPlanFollower g(p);
    g.update(0.005, plan(stride::common::Side::kRight, 0.125, nominal, nominal),
             0.5 * std::numbers::pi, true);
    EXPECT_NEAR(g.phaseRateDelta(feedback_delta), 2.3, 1e-9);
    p.supersedes_timing_feedback = true;
    p.timing_enabled = false;
    sp::StepPlanFollower h(p);
    h.update(0.005, plan(stride::common::Side::kRight, 0.125, nominal, nominal),
             0.5 * std::numbers::pi, true);
    EXPECT_NEAR(h.phaseRateDelta(feedback_delta), feedback_delta, 1e-12);
}

TEST(StepPlanFollower, EachAdaptationCanBeSwitchedOff) {
    sp::StepPlanFollowerParams p;
    p.timing_enabled = false;
    sp::StepPlanFollower timing_off(p);
    const Eigen::Vector2d nominal(0.05, 0.15);
    const auto in = plan(stride::common::Side::kRight, 0.125, Eigen::Vector2d(0.09, 0.15), nominal);
    EXPECT_EQ(timing_off.update(0.005, in, 0.5 * std::numbers::pi, true).frequency_delta_steps_s,
              0.0);
    EXPECT_GT(timing_off.output().step_offset.x(), 0.0);
    p.timing_enabled = true;
    p.location_enabled = false;
    sp::StepPlanFollower location_off(p);
    EXPECT_GT(location_off.update(0.005, in, 0.5 * std::numbers::pi, true).frequency_delta_steps_s,
              1.0);
    EXPECT_EQ(location_off.output().step_offset, Eigen::Vector2d::Zero());
    p.max_offset_rate_per_s = 0.0;
    EXPECT_THROW(sp::StepPlanFollower{p}, std::invalid_argument);
}
