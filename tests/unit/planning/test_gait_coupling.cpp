// Gait coupling: phase rate from the remaining time and phase, step sizes from the landing point.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "stride/planning/gait_coupling.hpp"

namespace sp = stride::planning;

namespace {
sp::PlannedStep step(stride::common::Side stance, double tt, Eigen::Vector2d u) {
    sp::PlannedStep s;
    s.valid = true;
    s.stance = stance;
    s.time_to_touchdown_s = tt;
    s.landing_m = u;
    return s;
}
}  // namespace

TEST(GaitCoupling, PhaseConvention) {
    EXPECT_EQ(sp::supportFootFromPhase(0.0), stride::common::Side::kRight);  // right touchdown at 0
    EXPECT_EQ(sp::supportFootFromPhase(1.0), stride::common::Side::kRight);
    EXPECT_EQ(sp::supportFootFromPhase(M_PI), stride::common::Side::kLeft);  // left touchdown at π
    EXPECT_EQ(sp::supportFootFromPhase(-M_PI), stride::common::Side::kLeft);
    EXPECT_EQ(sp::supportFootFromPhase(-0.5), stride::common::Side::kLeft);
    EXPECT_EQ(sp::supportFootFromPhase(2.0 * M_PI + 0.5), stride::common::Side::kRight);  // wrapped
    EXPECT_NEAR(sp::phaseToTouchdown(0.0), M_PI, 1e-12);
    EXPECT_NEAR(sp::phaseToTouchdown(M_PI / 2), M_PI / 2, 1e-12);
    EXPECT_NEAR(sp::phaseToTouchdown(M_PI), M_PI, 1e-12);
    EXPECT_NEAR(sp::phaseToTouchdown(-M_PI / 4), M_PI / 4, 1e-12);
    for (double mu = -3.2; mu < 3.2; mu += 0.01) {
        const double d = sp::phaseToTouchdown(mu);
        EXPECT_GT(d, 0.0);
        EXPECT_LE(d, M_PI + 1e-12);
    }
}

TEST(GaitCoupling, RateLandsOnThePlannedTouchdown) {
    sp::GaitCouplingParams p;
    // Right support, half the step's phase left, 0.25 s to go: 0.5 step in 0.25 s = 2 steps/s.
    auto c = sp::coupleGait(p, step(stride::common::Side::kRight, 0.25, {0.05, 0.15}), M_PI / 2);
    EXPECT_EQ(c.status, sp::GaitCouplingStatus::kOk);
    EXPECT_NEAR(c.frequency_steps_s, 2.0, 1e-12);
    // Integrating mu at π f for the remaining time reaches the touchdown (π) exactly.
    EXPECT_NEAR(M_PI / 2 + M_PI * c.frequency_steps_s * 0.25, M_PI, 1e-12);
    // A shortened step (push): same phase, 0.1 s left → faster.
    c = sp::coupleGait(p, step(stride::common::Side::kRight, 0.1, {0.05, 0.15}), M_PI / 2);
    EXPECT_EQ(c.frequency_steps_s, p.max_frequency_steps_s);  // 5 steps/s, beyond the clamp
    EXPECT_EQ(c.status, sp::GaitCouplingStatus::kFrequencyClamped);
    // The plan's age is subtracted.
    auto s = step(stride::common::Side::kLeft, 0.26, {0.0, -0.15});
    s.plan_age_s = 0.01;
    c = sp::coupleGait(p, s, -M_PI / 2);
    EXPECT_NEAR(c.frequency_steps_s, 2.0, 1e-12);
    // Touchdown overdue: maximum rate, flagged.
    c = sp::coupleGait(p, step(stride::common::Side::kLeft, 0.0, {0.0, -0.15}), -0.3);
    EXPECT_EQ(c.status, sp::GaitCouplingStatus::kFrequencyClamped);
    EXPECT_EQ(c.frequency_steps_s, p.max_frequency_steps_s);
    // A very long step: minimum rate.
    c = sp::coupleGait(p, step(stride::common::Side::kLeft, 5.0, {0.0, -0.15}), -M_PI / 2);
    EXPECT_EQ(c.frequency_steps_s, p.min_frequency_steps_s);
}

TEST(GaitCoupling, StepSizesFromTheLandingPoint) {
    sp::GaitCouplingParams p;
    p.pelvis_width_m = 0.15;
    // Left stance: the right foot at −l_p + W. Forward 5 cm, 2 cm to the left.
    auto c = sp::coupleGait(p, step(stride::common::Side::kLeft, 0.2, {0.05, -0.13}), -1.0);
    EXPECT_NEAR(c.sagittal_step_m, 0.05, 1e-12);
    EXPECT_NEAR(c.lateral_step_m, 0.02, 1e-12);
    EXPECT_NEAR(c.gait_command.x(), 0.05 / p.forward_step_per_unit_m, 1e-12);
    EXPECT_NEAR(c.gait_command.y(), 0.02 / p.sideways_step_per_unit_m, 1e-12);
    EXPECT_FALSE(c.command_saturated);
    // Right stance: the left foot at +l_p + W; backwards uses the backward calibration.
    c = sp::coupleGait(p, step(stride::common::Side::kRight, 0.2, {-0.03, 0.12}), 1.0);
    EXPECT_NEAR(c.lateral_step_m, -0.03, 1e-12);
    EXPECT_NEAR(c.gait_command.x(), -0.03 / p.backward_step_per_unit_m, 1e-12);
    // Nominal in-place step: zero command.
    c = sp::coupleGait(p, step(stride::common::Side::kRight, 0.2, {0.0, 0.15}), 1.0);
    EXPECT_NEAR(c.gait_command.norm(), 0.0, 1e-12);
    // A big recovery step saturates the command at ±1.
    c = sp::coupleGait(p, step(stride::common::Side::kRight, 0.2, {0.3, 0.4}), 1.0);
    EXPECT_TRUE(c.command_saturated);
    EXPECT_EQ(c.gait_command.x(), 1.0);
    EXPECT_EQ(c.gait_command.y(), 1.0);
}

TEST(GaitCoupling, InvalidOrMismatchedPlansAreNotUsed) {
    sp::GaitCouplingParams p;
    auto s = step(stride::common::Side::kRight, 0.2, {0.0, 0.15});
    s.valid = false;
    EXPECT_EQ(sp::coupleGait(p, s, 1.0).status, sp::GaitCouplingStatus::kPlanInvalid);
    s.valid = true;
    s.time_to_touchdown_s = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(sp::coupleGait(p, s, 1.0).status, sp::GaitCouplingStatus::kPlanInvalid);
    s.time_to_touchdown_s = 0.2;
    EXPECT_EQ(sp::coupleGait(p, s, std::nan("")).status, sp::GaitCouplingStatus::kPlanInvalid);
    // Right-stance plan while the phase says left support (the gait touched down first).
    const auto c = sp::coupleGait(p, s, -1.0);
    EXPECT_EQ(c.status, sp::GaitCouplingStatus::kSupportMismatch);
    EXPECT_STREQ(sp::toString(c.status), "support_mismatch");
}

TEST(GaitCoupling, StepOffsetIsZeroOnTheNominalPlanAndScaledOtherwise) {
    sp::GaitCouplingParams p;  // 0.10 m forward, 0.075 m backward, 0.05 m sideways per unit
    const Eigen::Vector2d nominal(0.05, 0.15);
    EXPECT_EQ(sp::stepOffsetCommand(p, nominal, nominal, {1.0, 1.0}), Eigen::Vector2d::Zero());
    // 3 cm longer and 1 cm wider than nominal.
    const auto o = sp::stepOffsetCommand(p, Eigen::Vector2d(0.08, 0.16), nominal, {1.0, 1.0});
    EXPECT_NEAR(o.x(), 0.3, 1e-12);
    EXPECT_NEAR(o.y(), 0.2, 1e-12);
    // Walking backward: the backward calibration.
    const auto b = sp::stepOffsetCommand(p, Eigen::Vector2d(-0.09, 0.15),
                                         Eigen::Vector2d(-0.06, 0.15), {1.0, 1.0});
    EXPECT_NEAR(b.x(), -0.4, 1e-12);
    // Clamped, and nothing from non-finite input.
    const auto c = sp::stepOffsetCommand(p, Eigen::Vector2d(0.5, -0.3), nominal, {0.6, 0.6});
    EXPECT_EQ(c, Eigen::Vector2d(0.6, -0.6));
    // Each axis its own bound.
    const auto d = sp::stepOffsetCommand(p, Eigen::Vector2d(0.5, -0.3), nominal, {0.6, 1.2});
    EXPECT_EQ(d, Eigen::Vector2d(0.6, -1.2));
    EXPECT_EQ(sp::stepOffsetCommand(p, Eigen::Vector2d(NAN, 0), nominal, {0.6, 0.6}),
              Eigen::Vector2d::Zero());
}
