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
    planner.reset(0.0, sp::Foot::kLeft, {0.0, 0.1}, {-0.35, -0.1}, 0.0, {1.0, 0.0});
    EXPECT_EQ(planner.plan().step_index, 0);
    EXPECT_EQ(planner.plan().stance_foot, sp::Foot::kLeft);
    EXPECT_NEAR(planner.plan().nominal.duration_s, 0.35, 1e-12);
    planner.switchSupport(0.35, {0.35, -0.1});
    EXPECT_EQ(planner.plan().step_index, 1);
    EXPECT_EQ(planner.plan().stance_foot, sp::Foot::kRight);
    EXPECT_LT((planner.plan().stance.origin_m - Eigen::Vector2d(0.35, -0.1)).norm(), 1e-15);
    // The old stance foot is the new swing foot's lift-off point.
    EXPECT_LT((planner.plan().swing.position_m - Eigen::Vector3d(0.0, 0.1, 0.0)).norm(), 1e-15);
    // Right stance: the nominal landing is to the left.
    EXPECT_NEAR(planner.plan().nominal.landing_m.y(), 0.2, 1e-15);
}

TEST(DcmStepPlanner, HeadingRotatesTheLandingPoint) {
    sp::DcmStepPlanner planner;
    const double h = 0.5;
    planner.reset(0.0, sp::Foot::kRight, {0.0, 0.0}, {0.0, 0.0}, h, {0.5, 0.0});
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
    planner.reset(0.0, sp::Foot::kLeft, stance, {-0.35, -0.1}, 0.0, v);
    Eigen::Vector2d xi =
        stance + sp::computeNominalStep(params.nominal, w, v, sp::Foot::kRight).dcm_offset_m;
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
