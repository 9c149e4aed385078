// walking::KidWalking, the composition of the kid's walking pipeline: with every feedback off the
// joint command is the CPG's pose (as a CPG of its own, fed the same command, makes it); the
// start-up blend and a stale or absent command hold the gait; the stop blends out to the halt
// pose; the feed-forward torques are the support models' on the command; the fused angle feedback
// and a followed step plan (its timing, landing and turn) change the gait, a plan not followed
// does not.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "stride/model/kid_robot.hpp"
#include "stride/planning/gait_coupling.hpp"
#include "stride/walking/kid_walking.hpp"

namespace sw = stride::walking;
namespace sg = stride::gait;
namespace sm = stride::model;
namespace sp = stride::planning;

namespace {

constexpr int64_t kPeriodUs = 5000;  // the kid's 200 Hz loop
constexpr double kPeriodS = 0.005;

std::shared_ptr<const sw::KidModels> models() {
    static const auto m =
        std::make_shared<const sw::KidModels>(sw::KidModels::fromModel(sm::RobotModel::fromUrdfFile(
            std::string(STRIDE_SOURCE_DIR) + "/config/robots/kid/robot.urdf",
            sm::kidJointOrder())));
    return m;
}

// A power-on pose other than the gait's halt pose, so that the start-up blend shows.
Eigen::VectorXd startPose() {
    return Eigen::VectorXd::Constant(18, 0.05);
}
std::array<double, 18> startCompliance() {
    std::array<double, 18> c{};
    c.fill(0.9);
    return c;
}

// Open loop, no feed-forward torques, no start-up blend: the CPG alone.
sw::KidWalkingParams openLoop() {
    sw::KidWalkingParams p;
    p.feedforward_torques = false;
    p.joint_command.startup_blend_s = 0.0;
    return p;
}

sw::KidWalking pipeline(const sw::KidWalkingParams& p) {
    return sw::KidWalking(p, models(), kPeriodS, startPose(), startCompliance());
}

// A walk command received at `now_us` (fresh).
sw::KidWalkingInput walking(int64_t now_us, double vx, double vy, double wz, bool walk = true) {
    sw::KidWalkingInput in;
    in.now_us = now_us;
    in.walk = {true, now_us, walk, vx, vy, wz};
    return in;
}

// The step plan that a planner following the gait would send now: the current stance, the next
// touchdown `timing` times the nominal time away, the landing `offset_m` from the nominal one.
sw::StepPlan planFor(const sg::CpgOutput& gait, int64_t now_us, double timing,
                     const Eigen::Vector2d& offset_m, double yaw_rad = 0.0) {
    sw::StepPlan p;
    p.received = true;
    p.valid = true;
    p.utime_us = now_us;
    p.support = sp::supportFootFromPhase(gait.phase_rad);
    // Phase to the next touchdown (at 0 and pi), at the nominal 2 steps/s (pi f rad/s, eq. 7).
    const double mu = gait.phase_rad;
    const double to_go_rad = mu >= 0.0 ? std::numbers::pi - mu : -mu;
    p.time_to_touchdown_s = timing * to_go_rad / (std::numbers::pi * 2.0);
    p.nominal_landing_m = {0.0, p.support == stride::common::Side::kLeft ? -0.1 : 0.1};
    p.landing_m = p.nominal_landing_m + offset_m;
    p.landing_yaw_rad = yaw_rad;
    p.nominal_step_duration_s = 0.5;
    return p;
}

double maxAbs(const Eigen::VectorXd& v) {
    return v.cwiseAbs().maxCoeff();
}

}  // namespace

TEST(KidWalking, WithTheFeedbackOffTheJointCommandIsTheCpgsPose) {
    for (const auto& [vx, vy, wz] : {std::tuple{0.1, 0.0, 0.0}, std::tuple{-0.08, 0.03, 0.0},
                                     std::tuple{0.05, -0.04, 0.2}, std::tuple{0.0, 0.0, -0.25}}) {
        const auto p = openLoop();
        auto w = pipeline(p);
        sg::Cpg cpg(p.cpg, models()->left, models()->right);
        for (int k = 0; k < 600; ++k) {
            const auto& out = w.step(walking(k * kPeriodUs, vx, vy, wz));
            const auto& ref = cpg.update(true, sg::toGaitCommand(vx, vy, wz, p.map), kPeriodS);
            ASSERT_EQ(out.joint.position_rad, ref.joint.toVector()) << k;
            ASSERT_EQ(out.gait.phase_rad, ref.phase_rad) << k;
            ASSERT_EQ(out.joint.compliance, p.cpg.compliance.toArray()) << k;
            ASSERT_EQ(out.feedforward_torque_nm, Eigen::VectorXd::Zero(18)) << k;
        }
        EXPECT_TRUE(w.output().gait.walking) << vx << " " << vy << " " << wz;
    }
}

TEST(KidWalking, TheGaitStartsOnlyAfterTheStartUpBlendFromThePowerOnPose) {
    for (double blend_s : {0.2, 0.5, 1.0}) {
        auto p = openLoop();
        p.joint_command.startup_blend_s = blend_s;
        auto w = pipeline(p);
        const auto& first = w.step(walking(0, 0.1, 0.0, 0.0));
        EXPECT_LT(maxAbs(first.joint.position_rad - startPose()), 1e-12) << blend_s;
        EXPECT_EQ(first.joint.compliance, startCompliance()) << blend_s;
        const int blend_cycles = static_cast<int>(std::lround(blend_s / kPeriodS));
        for (int k = 1; k < blend_cycles; ++k)
            ASSERT_EQ(w.step(walking(k * kPeriodUs, 0.1, 0.0, 0.0)).gait.state,
                      sg::CpgState::Standing)
                << blend_s << " " << k;
        // The cycle the blend ends on (give or take the rounding of its time) starts the gait.
        w.step(walking(blend_cycles * kPeriodUs, 0.1, 0.0, 0.0));
        EXPECT_NE(w.step(walking((blend_cycles + 1) * kPeriodUs, 0.1, 0.0, 0.0)).gait.state,
                  sg::CpgState::Standing)
            << blend_s;
    }
}

TEST(KidWalking, HaltAndAStaleOrMissingCommandNeverStartTheGait) {
    auto halt = openLoop();
    halt.walk_enabled = false;  // the controller `halt`
    for (double timeout_s : {0.05, 0.5}) {
        auto p = openLoop();
        p.command_timeout_s = timeout_s;
        auto w = pipeline(p), h = pipeline(halt), none = pipeline(p);
        for (int k = 0; k < 400; ++k) {
            const int64_t now = k * kPeriodUs;
            auto in = walking(now, 0.1, 0.0, 0.0);
            in.walk.received_us = -kPeriodUs - static_cast<int64_t>(timeout_s * 1e6);  // stale
            ASSERT_EQ(w.step(in).gait.state, sg::CpgState::Standing) << k;
            ASSERT_EQ(h.step(walking(now, 0.1, 0.0, 0.0)).gait.state, sg::CpgState::Standing);
            sw::KidWalkingInput nothing;
            nothing.now_us = now;
            ASSERT_EQ(none.step(nothing).gait.state, sg::CpgState::Standing);
        }
    }
}

TEST(KidWalking, ACommandThatGoesStaleBlendsOutToTheHaltPose) {
    for (double stop_blend_rad : {std::numbers::pi, 2 * std::numbers::pi}) {
        auto p = openLoop();
        p.cpg.stop_blend_phase_rad = stop_blend_rad;
        auto w = pipeline(p);
        const auto standing = w.step(walking(0, 0.0, 0.0, 0.0, false)).joint.position_rad;
        int64_t now = 0;
        for (int k = 1; k < 400; ++k) w.step(walking(now = k * kPeriodUs, 0.12, 0.0, 0.0));
        ASSERT_EQ(w.output().gait.state, sg::CpgState::Walking);
        // The last command ages: after command_timeout_s the gait stops at a step boundary and
        // blends out over stop_blend_phase_rad, continuously, back to the halt pose.
        auto in = walking(now, 0.12, 0.0, 0.0);
        int stopped_after = -1;
        Eigen::VectorXd prev = w.output().joint.position_rad;
        for (int k = 1; k < 1000 && stopped_after < 0; ++k) {
            in.now_us = now + k * kPeriodUs;
            const auto& out = w.step(in);
            ASSERT_LT(maxAbs(out.joint.position_rad - prev), 0.02) << k;  // no jump
            prev = out.joint.position_rad;
            if (out.gait.state == sg::CpgState::Standing) stopped_after = k;
        }
        ASSERT_GT(stopped_after, 0) << stop_blend_rad;
        const double stop_s = stopped_after * kPeriodS;
        const double blend_s = stop_blend_rad / (std::numbers::pi * p.cpg.frequency_steps_s);
        // The timeout, the command limiter's decay and at most a step to the boundary, then the
        // blend.
        EXPECT_GT(stop_s, p.command_timeout_s + blend_s) << stop_blend_rad;
        EXPECT_LT(stop_s, p.command_timeout_s + blend_s + 2.0) << stop_blend_rad;
        EXPECT_LT(maxAbs(w.output().joint.position_rad - standing), 1e-9) << stop_blend_rad;
    }
}

TEST(KidWalking, TheFeedForwardTorquesAreTheSupportModelsOnTheCommand) {
    auto p = openLoop();
    p.feedforward_torques = true;
    p.joint_command.startup_blend_s = 0.5;
    auto w = pipeline(p);
    const sm::FeedForwardTorques ff(models()->model);
    double largest_nm = 0.0;
    for (int k = 0; k < 500; ++k) {
        const auto& out = w.step(walking(k * kPeriodUs, 0.1, 0.02, 0.1));
        Eigen::VectorXd sc(2);
        sc << out.gait.support_coeff_left, out.gait.support_coeff_right;
        const auto& j = out.joint;
        ASSERT_EQ(out.feedforward_torque_nm,
                  ff.compute(j.position_rad, j.velocity_rad_s, j.acceleration_rad_s2, sc))
            << k;
        largest_nm = std::max(largest_nm, maxAbs(out.feedforward_torque_nm));
    }
    EXPECT_GT(largest_nm, 0.5);  // gravity on the stance leg: not a zero vector
}

TEST(KidWalking, TheFusedAngleFeedbackActsOnTheEstimateOnly) {
    auto p = openLoop();
    p.feedback_enabled = true;
    auto open = pipeline(openLoop()), blind = pipeline(p), tilted = pipeline(p);
    double differs_rad = 0.0;
    for (int k = 0; k < 600; ++k) {
        const int64_t now = k * kPeriodUs;
        const auto in = walking(now, 0.1, 0.0, 0.0);
        const auto& ref = open.step(in);
        // No estimate yet: the feedback does nothing.
        ASSERT_EQ(blind.step(in).joint.position_rad, ref.joint.position_rad) << k;
        auto est = in;
        est.estimate = {true, now, 0.0, 0.15};  // pitched forward far beyond the limit cycle
        differs_rad = std::max(
            differs_rad, maxAbs(tilted.step(est).joint.position_rad - ref.joint.position_rad));
    }
    EXPECT_GT(differs_rad, 0.01);
    EXPECT_GT(std::fabs(tilted.output().feedback.deviation.pitch_rad), 0.05);
}

TEST(KidWalking, AFollowedStepPlanTimesAndPlacesTheStepsAndTurns) {
    for (const double dx_m : {-0.02, 0.02, 0.04}) {
        auto p = openLoop();
        p.step_plan_enabled = true;
        auto open = pipeline(openLoop()), w = pipeline(p);
        for (int k = 0; k < 400; ++k) {
            auto in = walking(k * kPeriodUs, 0.1, 0.0, 0.0);
            open.step(in);
            // The same plan for the pipeline as the follower (the gait's timing and step, the
            // planned yaw change).
            in.plan = planFor(w.output().gait, in.now_us, 0.8, {dx_m, 0.0}, 0.05);
            w.step(in);
        }
        const auto& out = w.output();
        ASSERT_TRUE(out.step_plan.following) << dx_m;
        EXPECT_GT(out.step_plan.frequency_delta_steps_s, 0.0) << dx_m;  // touchdown sooner
        EXPECT_GT(out.gait.frequency_steps_s, open.output().gait.frequency_steps_s) << dx_m;
        EXPECT_GT(out.step_plan.step_offset.x() * dx_m, 0.0) << dx_m;  // the landing's side
        // The plan's 0.05 rad per 0.5 s step replaces the commanded yaw rate 0.
        EXPECT_GT(out.gait.gcv.z, 0.05) << dx_m;
        EXPECT_EQ(open.output().gait.gcv.z, 0.0);
    }
}

TEST(KidWalking, APlanNotFollowedLeavesTheGaitAsItIs) {
    // Invalid, stale, the wrong stance, or turning off (for the yaw only).
    for (int variant = 0; variant < 4; ++variant) {
        auto p = openLoop();
        p.step_plan_enabled = true;
        p.step_plan_turning = variant != 3;
        auto open = pipeline(openLoop()), w = pipeline(p);
        for (int k = 0; k < 400; ++k) {
            auto in = walking(k * kPeriodUs, 0.1, 0.0, 0.0);
            const auto& ref = open.step(in);
            in.plan = planFor(w.output().gait, in.now_us, 1.0, {0.0, 0.0}, 0.05);
            if (variant == 0) in.plan.valid = false;
            if (variant == 1) in.plan.utime_us -= 200000;  // older than max_plan_age_s
            if (variant == 2) in.plan.support = stride::common::opposite(in.plan.support);
            const auto& out = w.step(in);
            if (variant == 3) {
                ASSERT_EQ(out.gait.gcv.z, ref.gait.gcv.z) << k;
            } else {
                ASSERT_FALSE(out.step_plan.following) << variant << " " << k;
                ASSERT_EQ(out.joint.position_rad, ref.joint.position_rad) << variant << " " << k;
            }
        }
    }
}
