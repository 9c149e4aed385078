// GaitStepPlanner: no plan without a command or an estimate, support switching on the gait's
// phase (not on the planned touchdown) and on the timer, the learned limit cycle subtracted so an
// undisturbed but biased DCM still plans nominal steps, steering once per step, swing samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "stride/planning/gait_step_planner.hpp"

namespace sp = stride::planning;

namespace {

constexpr double kDt = 0.005;  // the step planner's 200 Hz

// Steering on the measured heading, support switching on the planned touchdown (no gait).
sp::GaitStepPlannerParams steeringOnTimer() {
    sp::GaitStepPlannerParams params;
    params.switch_on_gait_phase = false;
    params.heading_from_estimator = true;
    params.steering_enabled = true;
    return params;
}

sp::GaitStepPlannerInput walkingInput(double t) {
    sp::GaitStepPlannerInput in;
    in.time_s = t;
    in.walking = true;
    in.have_estimate = true;
    in.new_estimate = true;
    in.velocity_m_s = {0.3, 0.0};
    return in;
}

// The undisturbed LIPM's DCM of the current step (stance frame) plus `bias`: what a gait whose
// DCM deviates from the LIPM's by the same amount every step would measure.
Eigen::Vector2d lipmDcm(const sp::GaitStepPlanner& p, const sp::StepPlan& plan,
                        const Eigen::Vector2d& bias) {
    return sp::nominalDcm(plan.nominal, p.params().planner.lipm.omega(), plan.time_in_step_s) +
           bias;
}

// Walks `seconds` on the timer with the estimate on the planner's stance foot, the DCM at the
// LIPM's plus `bias`; returns the largest |landing - nominal landing| over the last second.
double walkOnTimer(sp::GaitStepPlanner& p, double seconds, const Eigen::Vector2d& bias) {
    double worst = 0.0;
    for (int k = 0; k * kDt < seconds; ++k) {
        auto in = walkingInput(k * kDt);
        if (p.output().valid) {
            in.estimate_support = p.output().plan.stance_foot;
            in.dcm_m = lipmDcm(p, p.output().plan, bias);
        }
        const auto& out = p.step(in);
        EXPECT_TRUE(out.valid);
        if (k * kDt > seconds - 1.0)
            worst = std::max(
                worst, (out.plan.adaptation.landing_local_m - out.plan.nominal.landing_m).norm());
    }
    return worst;
}

}  // namespace

TEST(GaitStepPlanner, NoPlanWhileStandingOrWithoutAnEstimate) {
    sp::GaitStepPlanner p;
    auto in = walkingInput(0.0);
    in.walking = false;
    in.dcm_m = {0.01, -0.02};
    auto out = p.step(in);
    EXPECT_FALSE(out.valid);
    EXPECT_EQ(out.status, sp::GaitStepPlannerStatus::kStanding);
    EXPECT_EQ(out.measured_dcm_m, in.dcm_m);  // passed through
    EXPECT_EQ(out.planned_dcm_m, in.dcm_m);
    EXPECT_TRUE(out.swing_time_s.empty());
    in.walking = true;
    in.have_estimate = false;
    EXPECT_EQ(p.step(in).status, sp::GaitStepPlannerStatus::kNoEstimate);
    in.have_estimate = true;
    out = p.step(in);
    EXPECT_TRUE(out.valid);
    EXPECT_EQ(out.plan.step_index, 0);
    EXPECT_EQ(out.swing_time_s.size(), 10u);
    EXPECT_EQ(out.swing_time_s.front(), 0.0);
    EXPECT_NEAR(out.swing_time_s.back(), out.plan.adaptation.time_to_touchdown_s, 1e-12);
}

TEST(GaitStepPlanner, SwitchesSupportWhenTheGaitPhaseEntersTheOtherFoot) {
    sp::GaitStepPlanner p;
    // Right support (mu in [0, π)) for far longer than the planned step: no switch on the timer.
    double t = 0.0;
    for (; t < 2.0; t += kDt) {
        auto in = walkingInput(t);
        in.gait_walking = true;
        in.gait_phase_rad = 1.0;
        const auto& out = p.step(in);
        ASSERT_EQ(out.status, sp::GaitStepPlannerStatus::kWalking);
        ASSERT_EQ(out.plan.stance_foot, stride::common::Side::kRight);
        ASSERT_EQ(out.plan.step_index, 0);
    }
    const Eigen::Vector2d landing = p.output().plan.landing_world_m;
    auto in = walkingInput(t);
    in.gait_walking = true;
    in.gait_phase_rad = -3.0;  // left support
    const auto& out = p.step(in);
    EXPECT_EQ(out.plan.stance_foot, stride::common::Side::kLeft);
    EXPECT_EQ(out.plan.step_index, 1);
    // The new stance foot stands where the last cycle planned the landing.
    EXPECT_LT((out.plan.stance.origin_m - landing).norm(), 1e-12);
}

TEST(GaitStepPlanner, WithoutAWalkingGaitSwitchesAtThePlannedTouchdown) {
    sp::GaitStepPlanner p;
    int switches = 0, last_index = 0;
    double last_switch_s = 0.0, planned_touchdown_s = 0.0;
    for (double t = 0.0; t < 3.0; t += kDt) {
        auto in = walkingInput(t);
        in.gait_walking = false;  // a gait that does not walk: its phase tells nothing
        in.gait_phase_rad = 1.0;
        const auto& out = p.step(in);
        ASSERT_EQ(out.status, sp::GaitStepPlannerStatus::kWalkingOnTimer);
        if (out.plan.step_index != last_index) {
            ++switches;
            last_index = out.plan.step_index;
            // At the first cycle at or after the planned touchdown.
            EXPECT_GE(t, planned_touchdown_s - 1e-9);
            EXPECT_LT(t, planned_touchdown_s + kDt + 1e-9);
            last_switch_s = t;
        }
        planned_touchdown_s = out.plan.touchdown_time_s;
    }
    EXPECT_GE(switches, 5);
    EXPECT_GT(last_switch_s, 2.0);
}

TEST(GaitStepPlanner, LimitCycleMakesABiasedButUndisturbedWalkPlanNominalSteps) {
    // A gait whose DCM is 3 cm ahead and 2 cm inwards of the LIPM's all the time.
    const Eigen::Vector2d bias(0.03, 0.02);
    sp::GaitStepPlannerParams with;
    with.switch_on_gait_phase = false;
    sp::GaitStepPlannerParams without = with;
    without.limit_cycle.enabled = false;
    without.step_model.enabled = false;  // the measured DCM as it is
    sp::GaitStepPlanner a(with), b(without);
    const double adapted_with = walkOnTimer(a, 20.0, bias);
    const double adapted_without = walkOnTimer(b, 20.0, bias);
    std::printf(
        "largest |landing - nominal| over the last second: %.4f m with the limit cycle, "
        "%.4f m without\n",
        adapted_with, adapted_without);
    // Without the limit cycle the planner keeps correcting the bias; with it, after the warm-up,
    // the steps are nominal to well under the bias.
    EXPECT_GT(adapted_without, 0.01);
    EXPECT_LT(adapted_with, 0.15 * adapted_without);
    // The DCM planned on is the measured one minus the learned bias.
    EXPECT_LT((a.output().measured_dcm_m - a.output().planned_dcm_m - bias).norm(), 0.005);
    EXPECT_EQ(b.output().measured_dcm_m, b.output().planned_dcm_m);
}

TEST(GaitStepPlanner, SteersOncePerStepTowardsTheDirection) {
    sp::GaitStepPlannerParams params = steeringOnTimer();
    sp::GaitStepPlanner p(params);
    double yaw = 0.0;
    int steered = 0, steps = 0, last_index = 0;
    for (double t = 0.0; t < 4.0; t += kDt) {
        auto in = walkingInput(t);
        in.target.mode = sp::SteeringMode::kDirection;
        in.target.direction_rad = std::numbers::pi / 2;
        in.yaw_rate_rad_s = -1.0;  // the command's yaw rate is replaced while steering
        in.yaw_rad = yaw;
        in.support_foot_yaw_rad = yaw;
        if (p.output().valid) in.estimate_support = p.output().plan.stance_foot;
        const auto& out = p.step(in);
        steered += out.steered_step;
        if (out.plan.step_index != last_index) {
            ++steps;
            last_index = out.plan.step_index;
            // Each step turns by at most Q_sat, to the left (towards +90°).
            EXPECT_GT(out.plan.nominal.yaw_change_rad, 0.0);
            EXPECT_LE(out.plan.nominal.yaw_change_rad, params.steering.saturation_rad + 1e-9);
        }
        // The trunk and the feet follow the planned heading.
        yaw = out.plan.stance.heading_rad;
    }
    EXPECT_EQ(steered, steps + 1);  // the first step at reset, then one per switch
    EXPECT_GT(steps, 5);
    EXPECT_EQ(p.output().status, sp::GaitStepPlannerStatus::kSteering);
}

TEST(GaitStepPlanner, SteeringWithoutTheMeasuredHeadingIsRejected) {
    sp::GaitStepPlannerParams params;
    params.steering_enabled = true;
    EXPECT_THROW(sp::GaitStepPlanner{params}, std::invalid_argument);
}

// q0 (eq. 39) from the feet, not the trunk: feet along the target direction and a trunk yawed
// 0.2 rad off it (the gait's hip yaw): from the feet no step is turned; with q0_from_feet off the
// trunk's offset is steered against at Q_sat per step. The step frames take q0's heading.
TEST(GaitStepPlanner, WalkingDirectionFromTheFeetNotTheTrunk) {
    for (const bool from_feet : {true, false}) {
        sp::GaitStepPlannerParams params = steeringOnTimer();
        params.q0_from_feet = from_feet;
        sp::GaitStepPlanner p(params);
        double largest_turn = 0.0, largest_heading = 0.0;
        int steps = 0;
        for (double t = 0.0; t < 3.0; t += kDt) {
            auto in = walkingInput(t);
            in.target.mode = sp::SteeringMode::kDirection;
            in.yaw_rad = 0.2;
            in.support_foot_yaw_rad = 0.0;
            if (p.output().valid) in.estimate_support = p.output().plan.stance_foot;
            const auto& out = p.step(in);
            if (out.steered_step) ++steps;
            largest_turn = std::max(largest_turn, std::abs(out.plan.nominal.yaw_change_rad));
            largest_heading = std::max(largest_heading, std::abs(out.plan.stance.heading_rad));
            EXPECT_NEAR(out.walking_direction_rad, from_feet ? 0.0 : 0.2, 1e-12);
        }
        EXPECT_GT(steps, 4);
        if (from_feet) {
            EXPECT_EQ(largest_turn, 0.0);
            EXPECT_EQ(largest_heading, 0.0);
        } else {
            EXPECT_NEAR(largest_turn, params.steering.saturation_rad, 1e-12);
            EXPECT_NEAR(largest_heading, 0.2, 1e-12);
        }
    }
}

// The steering lag (a Smith predictor on the per-step turn): a gait whose feet show a planned turn
// only `lag` steps later. Steering on the measured q0 overshoots the target direction by about the
// turns still in flight (and at gain 1 keeps swinging round it); with lag_steps = lag the planner
// steers on the predicted direction and the walked heading reaches the target without overshoot.
TEST(GaitStepPlanner, SteeringLagStepsRemovesTheOvershootOfADelayedGait) {
    constexpr int kLag = 2;
    constexpr double kTarget = std::numbers::pi / 2;
    for (const int lag_steps : {0, kLag}) {
        sp::GaitStepPlannerParams params = steeringOnTimer();
        params.steering_lag_steps = lag_steps;
        params.q0_from_feet = false;  // q0 = the walked heading itself: the delay alone
        sp::GaitStepPlanner p(params);
        std::vector<double> turns;  // planned per step
        double walked = 0.0, most = 0.0;
        int last_index = -1;
        for (double t = 0.0; t < 12.0; t += kDt) {
            auto in = walkingInput(t);
            in.target.mode = sp::SteeringMode::kDirection;
            in.target.direction_rad = kTarget;
            in.yaw_rad = in.support_foot_yaw_rad = walked;
            if (p.output().valid) in.estimate_support = p.output().plan.stance_foot;
            const auto& out = p.step(in);
            if (out.plan.step_index != last_index) {
                last_index = out.plan.step_index;
                turns.push_back(out.plan.nominal.yaw_change_rad);
                // The gait: the feet show every planned turn but the newest kLag.
                walked = 0.0;
                for (std::size_t j = 0; j + kLag < turns.size(); ++j) walked += turns[j];
                most = std::max(most, walked);
            }
        }
        std::printf("lag_steps %d: walked heading %.4f rad (target %.4f), largest %.4f rad\n",
                    lag_steps, walked, kTarget, most);
        if (lag_steps == kLag) {
            EXPECT_NEAR(walked, kTarget, 1e-9);
            EXPECT_LT(most, kTarget + 1e-9);
        } else {
            // The turns in flight walk past the target, and at Q_sat per step the loop keeps
            // swinging round it (the ±25° swing of the kid's S11 runs with a 2–3 step lag).
            EXPECT_GT(most, kTarget + 0.05);
        }
    }
}

// A destination once reached stays reached: the robot (its CoM carried along x at 0.3 m/s by the
// estimate, the feet straight) walks past (0.6, 0) and on to x = 1.5 m without a turn; without
// the latch eq. (54) would flip by π past it and turn it round. A new destination steers again.
TEST(GaitStepPlanner, ADestinationOnceReachedStaysReached) {
    sp::GaitStepPlannerParams params = steeringOnTimer();
    sp::GaitStepPlanner p(params);
    const double v = 0.3;
    double step_start = 0.0, reached_at_x = -1.0, turn_after = 0.0;
    int last_index = 0;
    Eigen::Vector2d destination(0.6, 0.0);
    bool steered_to_second = false;
    for (double t = 0.0; t < 6.0; t += kDt) {
        auto in = walkingInput(t);
        in.target.mode = sp::SteeringMode::kDestination;
        if (t > 5.0) destination = {2.0, 1.0};  // a new target, ahead and to the left
        in.target.destination_m = destination;
        if (p.output().valid) in.estimate_support = p.output().plan.stance_foot;
        // The CoM at v t along x: relative to the support foot placed under it at the switch.
        in.com_m = {v * (t - step_start), 0.0};
        const auto& out = p.step(in);
        if (out.plan.step_index != last_index) {
            last_index = out.plan.step_index;
            step_start = t;
            const bool reached = out.status == sp::GaitStepPlannerStatus::kDestinationReached;
            if (reached && reached_at_x < 0) reached_at_x = v * t;
            if (t <= 5.0 && reached_at_x >= 0)
                turn_after = std::max(turn_after, std::abs(out.plan.nominal.yaw_change_rad));
            if (t > 5.0 && out.plan.nominal.yaw_change_rad > 0.0) steered_to_second = true;
        }
    }
    std::printf("reached at x = %.2f m, largest turn after it %.3f rad\n", reached_at_x,
                turn_after);
    // Reached by the feet's midpoint, which trails the CoM by up to a step length (0.15 m).
    EXPECT_GT(reached_at_x, 0.6 - params.steering.arrival_radius_m);
    EXPECT_LT(reached_at_x, 0.6 + params.steering.arrival_radius_m + 0.15);
    EXPECT_EQ(turn_after, 0.0);  // up to x = 1.5 m, 0.9 m past the destination
    EXPECT_TRUE(steered_to_second);
}
