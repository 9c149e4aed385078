// DcmStepPlanner: frames, support switching and an undisturbed LIPM walk that stays nominal.
#include <gtest/gtest.h>

#include <cmath>

#include "stride/planning/step_planner.hpp"

namespace sp = stride::planning;

TEST(StanceFrame, RoundTripAndRotation) {
    sp::StanceFrame f;
    f.origin_m = {1.0, 2.0};
    f.heading_rad = M_PI / 2;
    const Eigen::Vector2d local(0.3, -0.2);
    const Eigen::Vector2d w = f.toWorld(local);
    EXPECT_NEAR(w.x(), 1.2, 1e-12);  // local x along world y, local −y along world +x
    EXPECT_NEAR(w.y(), 2.3, 1e-12);
    EXPECT_LT((f.toLocal(w) - local).norm(), 1e-12);
}

TEST(DcmStepPlanner, SupportSwitchingAndIndices) {
    sp::DcmStepPlanner planner;
    planner.reset(0.0, stride::common::Side::kLeft, {0.0, 0.1}, {-0.35, -0.1}, 0.0, {1.0, 0.0});
    EXPECT_EQ(planner.plan().step_index, 0);
    EXPECT_EQ(planner.plan().stance_foot, stride::common::Side::kLeft);
    EXPECT_NEAR(planner.plan().nominal.duration_s, 0.35, 1e-12);
    planner.switchSupport(0.35, {0.35, -0.1});
    EXPECT_EQ(planner.plan().step_index, 1);
    EXPECT_EQ(planner.plan().stance_foot, stride::common::Side::kRight);
    EXPECT_LT((planner.plan().stance.origin_m - Eigen::Vector2d(0.35, -0.1)).norm(), 1e-15);
    // The old stance foot is the new swing foot's lift-off point.
    EXPECT_LT((planner.plan().swing.position_m - Eigen::Vector3d(0.0, 0.1, 0.0)).norm(), 1e-15);
    // Right stance: the nominal landing is to the left.
    EXPECT_NEAR(planner.plan().nominal.landing_m.y(), 0.2, 1e-15);
}

TEST(DcmStepPlanner, HeadingRotatesTheLandingPoint) {
    sp::DcmStepPlanner planner;
    const double h = 0.5;
    planner.reset(0.0, stride::common::Side::kRight, {0.0, 0.0}, {0.0, 0.0}, h, {0.5, 0.0});
    const sp::NominalStep& n = planner.plan().nominal;
    // Undisturbed DCM expressed in the world frame.
    const Eigen::Vector2d xi_local = (n.landing_m + n.dcm_offset_m) / n.tau;
    const sp::StanceFrame& f = planner.plan().stance;
    const sp::StepPlan& plan = planner.update(0.0, f.toWorld(xi_local), {0.5, 0.0});
    EXPECT_LT((plan.landing_world_m - f.toWorld(n.landing_m)).norm(), 1e-9);
    EXPECT_NEAR(std::atan2(plan.landing_world_m.y(), plan.landing_world_m.x()),
                h + std::atan2(n.landing_m.y(), n.landing_m.x()), 1e-9);
}

TEST(DcmStepPlanner, UndisturbedWalkStaysNominal) {
    sp::StepPlannerParams params;
    sp::DcmStepPlanner planner(params);
    const double w = planner.omega();
    const Eigen::Vector2d v(1.0, 0.0);
    Eigen::Vector2d stance(0.0, 0.1);
    planner.reset(0.0, stride::common::Side::kLeft, stance, {-0.35, -0.1}, 0.0, v);
    Eigen::Vector2d xi =
        stance +
        sp::computeNominalStep(params.nominal, w, v, stride::common::Side::kRight).dcm_offset_m;
    const double dt = 0.005;
    int steps = 0;
    for (int k = 0; steps < 8 && k < 1000; ++k) {
        const double t = k * dt;
        const sp::StepPlan& plan = planner.update(t, xi, v);
        EXPECT_NEAR(plan.adaptation.step_duration_s, 0.35, 1e-9);
        EXPECT_TRUE(plan.adaptation.nominal_offset_met);
        EXPECT_EQ(plan.swing_status, sp::SwingHeightStatus::kOptimal);
        const double t_next = t + dt;
        if (planner.touchdownDue(t_next)) {
            const double ttd = plan.touchdown_time_s;
            xi = sp::dcmAfter(xi, stance, w, ttd - t);
            const Eigen::Vector2d landed = plan.landing_world_m;
            EXPECT_NEAR(landed.x() - stance.x(), 0.35, 1e-9);
            EXPECT_NEAR(std::abs(landed.y() - stance.y()), 0.2, 1e-9);
            stance = landed;
            planner.switchSupport(ttd, landed);
            xi = sp::dcmAfter(xi, stance, w, t_next - ttd);
            ++steps;
        } else {
            xi = sp::dcmAfter(xi, stance, w, dt);
        }
    }
    EXPECT_NEAR(planner.plan().step_start_time_s, 8 * 0.35, 1e-9);
}

// Turning on the LIPM: with ω_z the step frame turns by ω_z T_nom at every step, the landing
// yaw is that turn, the QP's bounds hold in each rotated stance frame (after a quarter turn the
// steps go along world y, outside the heading-0 frame's bounds), and the feet go round a circle.
TEST(DcmStepPlanner, YawRateTurnsTheStepFramePerStepAndTheBoundsWithIt) {
    sp::StepPlannerParams params;
    sp::DcmStepPlanner planner(params);
    const double w = planner.omega();
    const Eigen::Vector2d v(0.4, 0.0);
    const double wz = 0.5;
    Eigen::Vector2d stance(0.0, 0.1);
    planner.reset(0.0, stride::common::Side::kLeft, stance, {0.0, -0.1}, 0.0, v, wz);
    const double t_nom = planner.plan().nominal.duration_s;
    const double psi = wz * t_nom;
    Eigen::Vector2d xi = stance + Eigen::Vector2d(0.0, -0.05);
    const double dt = 0.005;
    const auto& lim = params.nominal.limits;
    int steps = 0;
    bool outside_heading0_bounds = false;
    for (int k = 0; steps < 16 && k < 4000; ++k) {
        const double t = k * dt;
        const sp::StepPlan& plan = planner.update(t, xi, v, wz);
        EXPECT_NEAR(plan.stance.heading_rad, steps * psi, 1e-9);
        EXPECT_NEAR(plan.landing_heading_rad - plan.stance.heading_rad, psi, 1e-12);
        const Eigen::Vector2d u = plan.stance.toLocal(plan.landing_world_m);
        const double side = plan.stance_foot == stride::common::Side::kLeft ? -1.0 : 1.0;
        EXPECT_GE(u.x(), lim.step_length_min_m - 1e-6);
        EXPECT_LE(u.x(), lim.step_length_max_m + 1e-6);
        EXPECT_GE(side * u.y(), lim.step_width_min_m - 1e-6);
        EXPECT_LE(side * u.y(), lim.step_width_max_m + 1e-6);
        sp::StanceFrame heading0 = plan.stance;
        heading0.heading_rad = 0.0;
        const Eigen::Vector2d u0 = heading0.toLocal(plan.landing_world_m);
        if (side * u0.y() < lim.step_width_min_m || side * u0.y() > lim.step_width_max_m)
            outside_heading0_bounds = true;
        const double t_next = t + dt;
        if (planner.touchdownDue(t_next)) {
            const double ttd = plan.touchdown_time_s;
            xi = sp::dcmAfter(xi, stance, w, ttd - t);
            stance = plan.landing_world_m;
            planner.switchSupport(ttd, stance);
            xi = sp::dcmAfter(xi, stance, w, t_next - ttd);
            ++steps;
        } else {
            xi = sp::dcmAfter(xi, stance, w, dt);
        }
    }
    EXPECT_EQ(steps, 16);
    EXPECT_TRUE(outside_heading0_bounds);
    EXPECT_NEAR(planner.plan().stance.heading_rad, 16 * psi, 1e-9);  // 16 steps: > a quarter turn
    EXPECT_GT(16 * psi, M_PI / 2);
    // The walked heading: from the first stance foot to the last, the chord of the turn.
    EXPECT_GT(stance.y(), 0.3);
}
