// Stage 1, eq. (6)–(10), against hand-computed values for several velocities.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "stride/planning/lipm.hpp"
#include "stride/planning/nominal_step.hpp"

namespace sp = stride::planning;

namespace {

const double kW = sp::LipmParams{}.omega();

void expectEq10(const sp::NominalStep& n, stride::common::Side stance, double lp) {
    const double tau = std::exp(kW * n.duration_s);
    EXPECT_NEAR(n.tau, tau, 1e-12);
    EXPECT_NEAR(n.dcm_offset_m.x(), n.length_m / (tau - 1.0), 1e-12);
    const double sign = stance == stride::common::Side::kLeft ? 1.0 : -1.0;  // (−1)^n
    EXPECT_NEAR(n.dcm_offset_m.y(), sign * lp / (1.0 + tau) - n.width_m / (1.0 - tau), 1e-12);
}

}  // namespace

TEST(NominalStep, ForwardVelocitiesMatchEq9) {
    sp::NominalStepParams p;
    struct Case {
        double vx, t_nom;
    };
    // B_l = max(L_min/|v|, T_min), B_u = min(L_max/|v|, T_max), T = (B_l + B_u)/2.
    const Case cases[] = {{0.0, 0.5},
                          {0.3, 0.5},
                          {0.5, 0.5},
                          {1.0, 0.35},
                          {1.5, (0.2 + 1 / 3.0) / 2},
                          {2.5, 0.2},
                          {-0.8, (0.2 + 0.625) / 2}};
    for (const Case& c : cases) {
        for (stride::common::Side stance :
             {stride::common::Side::kLeft, stride::common::Side::kRight}) {
            const sp::NominalStep n = sp::computeNominalStep(p, kW, {c.vx, 0.0}, stance);
            EXPECT_TRUE(n.velocity_feasible);
            EXPECT_NEAR(n.duration_s, c.t_nom, 1e-12) << "v " << c.vx;
            EXPECT_NEAR(n.length_m, c.vx * c.t_nom, 1e-12);
            EXPECT_NEAR(n.width_m, 0.0, 1e-15);
            EXPECT_NEAR(n.landing_m.y(), stance == stride::common::Side::kLeft ? -0.2 : 0.2, 1e-15);
            expectEq10(n, stance, 0.2);
        }
    }
    // The paper's S6 (1 m/s) and S7 (in place) values.
    const sp::NominalStep s6 =
        sp::computeNominalStep(p, kW, {1.0, 0.0}, stride::common::Side::kLeft);
    EXPECT_NEAR(s6.duration_lower_bound_s, 0.2, 1e-15);
    EXPECT_NEAR(s6.duration_upper_bound_s, 0.5, 1e-15);
    EXPECT_NEAR(s6.length_m, 0.35, 1e-12);
}

TEST(NominalStep, UnreachableVelocitySaturates) {
    sp::NominalStepParams p;
    const sp::NominalStep n =
        sp::computeNominalStep(p, kW, {3.0, 0.0}, stride::common::Side::kLeft);
    EXPECT_FALSE(n.velocity_feasible);
    EXPECT_NEAR(n.duration_s, 0.2, 1e-12);
    EXPECT_NEAR(n.length_m, 0.5, 1e-12);
}

TEST(NominalStep, LateralVelocityBothBoundModes) {
    sp::NominalStepParams p;
    // Paper eq. (7) as printed: W_min/|v_y| = 0.5 ≤ T ≤ min(W_max/|v_y| = 2, T_max = 0.8).
    p.lateral_timing_bound = sp::LateralTimingBound::kPaperEq7;
    sp::NominalStep n = sp::computeNominalStep(p, kW, {0.0, 0.2}, stride::common::Side::kRight);
    EXPECT_NEAR(n.duration_s, 0.65, 1e-12);
    EXPECT_NEAR(n.width_m, 0.13, 1e-12);
    EXPECT_NEAR(n.landing_m.y(), 0.2 + 0.13, 1e-12);
    expectEq10(n, stride::common::Side::kRight, 0.2);
    // Foot-separation mode: |W| ≤ min(W_max − l_p, l_p − W_min) = 0.1 → T ≤ 0.5.
    p.lateral_timing_bound = sp::LateralTimingBound::kFootSeparation;
    n = sp::computeNominalStep(p, kW, {0.0, 0.2}, stride::common::Side::kLeft);
    EXPECT_NEAR(n.duration_s, 0.35, 1e-12);
    EXPECT_NEAR(n.width_m, 0.07, 1e-12);
    EXPECT_NEAR(n.landing_m.y(), -0.2 + 0.07, 1e-12);
    expectEq10(n, stride::common::Side::kLeft, 0.2);
    // Combined with forward walking.
    n = sp::computeNominalStep(p, kW, {1.0, -0.1}, stride::common::Side::kRight);
    EXPECT_NEAR(n.duration_s, 0.35, 1e-12);
    EXPECT_NEAR(n.width_m, -0.035, 1e-12);
    expectEq10(n, stride::common::Side::kRight, 0.2);
}

// The nominal offsets of eq. (10) make the undisturbed gait periodic: stepping at T_nom onto
// the nominal landing points reproduces b_nom at every touchdown.
TEST(NominalStep, OffsetsAreTheFixedPointOfTheLipmGait) {
    sp::NominalStepParams p;
    for (const Eigen::Vector2d& v : {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.4, 0.15),
                                     Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(-0.3, -0.1)}) {
        stride::common::Side stance = stride::common::Side::kLeft;
        Eigen::Vector2d foot(0, 0);
        // DCM at the start of the first (left) step = end offset of a right-stance step.
        Eigen::Vector2d xi =
            foot + sp::computeNominalStep(p, kW, v, stride::common::Side::kRight).dcm_offset_m;
        for (int k = 0; k < 6; ++k) {
            const sp::NominalStep n = sp::computeNominalStep(p, kW, v, stance);
            const Eigen::Vector2d xi_T = sp::dcmAfter(xi, foot, kW, n.duration_s);
            const Eigen::Vector2d next = foot + n.landing_m;
            EXPECT_LT(((xi_T - next) - n.dcm_offset_m).norm(), 1e-12) << v.transpose();
            foot = next;
            xi = xi_T;
            stance = stride::common::opposite(stance);
        }
    }
}

// Turning (ω_z): the landing is the body's arc plus the pelvis half-width turned by ψ = ω_z T.
TEST(NominalStep, TurningRotatesTheStepFrame) {
    sp::NominalStepParams p;
    const double lp = p.pelvis_width_m;
    // On the spot, left stance: c₀ = (0, −l_p/2), landing c₀ + R(ψ) c₀.
    const double wz = 0.6;
    const sp::NominalStep s =
        sp::computeNominalStep(p, kW, {0.0, 0.0}, stride::common::Side::kLeft, wz);
    const double psi = wz * s.duration_s;
    EXPECT_NEAR(s.yaw_change_rad, psi, 1e-15);
    EXPECT_NEAR(s.landing_m.x(), 0.5 * lp * std::sin(psi), 1e-12);
    EXPECT_NEAR(s.landing_m.y(), -0.5 * lp * (1.0 + std::cos(psi)), 1e-12);
    // Forward and turning, right stance: body arc of radius v/ω_z, chord angle ψ/2.
    const double vx = 0.4;
    const sp::NominalStep f =
        sp::computeNominalStep(p, kW, {vx, 0.0}, stride::common::Side::kRight, wz);
    const double q = wz * f.duration_s, r = vx / wz;
    const Eigen::Vector2d c0(0.0, 0.5 * lp);
    const Eigen::Vector2d arc(r * std::sin(q), r * (1.0 - std::cos(q)));
    const Eigen::Vector2d expect =
        c0 + arc + Eigen::Vector2d(-0.5 * lp * std::sin(q), 0.5 * lp * std::cos(q));
    EXPECT_LT((f.landing_m - expect).norm(), 1e-12);
    // The DCM offset is the straight step's, turned by ψ; duration and tau are the straight ones.
    const sp::NominalStep straight =
        sp::computeNominalStep(p, kW, {vx, 0.0}, stride::common::Side::kRight);
    EXPECT_EQ(f.duration_s, straight.duration_s);
    EXPECT_NEAR(f.dcm_offset_m.norm(), straight.dcm_offset_m.norm(), 1e-12);
    EXPECT_NEAR(std::atan2(f.dcm_offset_m.y(), f.dcm_offset_m.x()) -
                    std::atan2(straight.dcm_offset_m.y(), straight.dcm_offset_m.x()),
                q, 1e-12);
    // A tiny yaw rate is continuous with the straight step (the series branch).
    const sp::NominalStep e =
        sp::computeNominalStep(p, kW, {vx, 0.05}, stride::common::Side::kLeft, 1e-6);
    const sp::NominalStep z =
        sp::computeNominalStep(p, kW, {vx, 0.05}, stride::common::Side::kLeft);
    EXPECT_LT((e.landing_m - z.landing_m).norm(), 1e-6);
}

// A sharp turn toward the stance side would cross the feet: the landing stays within the
// stance-dependent lateral bounds of this step's frame.
TEST(NominalStep, TurningLandingHeldWithinBounds) {
    sp::NominalStepParams p;
    for (double wz : {-3.0, -1.0, 1.0, 3.0}) {
        for (stride::common::Side stance :
             {stride::common::Side::kLeft, stride::common::Side::kRight}) {
            const sp::NominalStep s = sp::computeNominalStep(p, kW, {0.5, 0.0}, stance, wz);
            const double side = stance == stride::common::Side::kLeft ? -1.0 : 1.0;
            EXPECT_GE(side * s.landing_m.y(), p.limits.step_width_min_m - 1e-12);
            EXPECT_LE(side * s.landing_m.y(), p.limits.step_width_max_m + 1e-12);
            EXPECT_GE(s.landing_m.x(), p.limits.step_length_min_m - 1e-12);
            EXPECT_LE(s.landing_m.x(), p.limits.step_length_max_m + 1e-12);
        }
    }
}

// A constant (v_x, ω_z) plan, stage 1 chained step by step with the frame turned by ψ = ω_z T per
// step, is a circle: the body path has radius r = v_x / ω_z, so the inner (left, turning left)
// foot lands on radius r − l_p/2 and the outer on r + l_p/2, and a full turn takes 2π / ψ steps.
TEST(NominalStep, ConstantYawRatePlanIsACircleOfTheRightRadius) {
    sp::NominalStepParams p;  // the kid's: stride::planning::kidRobotStepPlanner().nominal
    p.pelvis_width_m = 0.15;
    p.limits = {-0.15, 0.15, 0.11, 0.26, 0.3, 0.7};
    const double w = std::sqrt(9.81 / 0.45);
    for (const double wz : {0.2, 0.5, -0.4}) {
        const double vx = 0.1, r = vx / wz;
        // Left stance at the origin, heading 0: the body centre l_p/2 to its right, the centre of
        // the turn r to the body's left.
        Eigen::Vector2d foot(0.0, 0.0);
        double heading = 0.0, turned = 0.0;
        stride::common::Side stance = stride::common::Side::kLeft;
        const Eigen::Vector2d centre(0.0, -0.5 * p.pelvis_width_m + r);
        for (int k = 0; k < 140; ++k) {
            const sp::NominalStep s = sp::computeNominalStep(p, w, {vx, 0.0}, stance, wz);
            EXPECT_NEAR(s.yaw_change_rad, wz * s.duration_s, 1e-15);
            const double side = stance == stride::common::Side::kLeft ? 1.0 : -1.0;  // on the left
            // Inner foot: the one on the turn's side (left for ω_z > 0).
            const double radius = std::abs(r) - (side * wz > 0 ? 0.5 : -0.5) * p.pelvis_width_m;
            EXPECT_NEAR((foot - centre).norm(), radius, 1e-9) << wz << " step " << k;
            foot += Eigen::Rotation2Dd(heading) * s.landing_m;
            heading += s.yaw_change_rad;
            turned += std::abs(s.yaw_change_rad);
            stance = stride::common::opposite(stance);
        }
        EXPECT_GT(turned, 2.0 * M_PI);  // at least one full circle walked
    }
}
