// Central pattern generator (fused-angle paper §III-C): phase update (eq. 7), waveform continuity
// of position and velocity at every phase boundary (including start and stop blending), gait
// command limiting.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "kid_legs.hpp"
#include "stride/gait/cpg.hpp"

using namespace stride;
using namespace stride::gait;
using stride::gait::test::legs;

namespace {

// Left and right limits of f and of its slope at x.
template <typename F>
void expectC1At(F f, double x, const char* what, double tol_value = 1e-6, double tol_slope = 1e-3) {
    const double h = 1e-7, d = 1e-5;
    const double left = f(x - h), right = f(x + h);
    EXPECT_NEAR(left, right, tol_value) << what << " value jumps at " << x;
    const double sl = (f(x - h) - f(x - h - d)) / d;
    const double sr = (f(x + h + d) - f(x + h)) / d;
    EXPECT_NEAR(sl, sr, tol_slope) << what << " slope jumps at " << x;
}

}  // namespace

TEST(CpgPhase, AdvancesByEquation7AndWraps) {
    EXPECT_NEAR(advancePhase(0.0, 2.0, 0.01), std::numbers::pi * 2.0 * 0.01, 1e-12);
    // One step = pi: at f = 2 steps/s, 0.5 s from touchdown of the right leg (0) is the left
    // leg's touchdown (pi), 1 s is back to 0.
    double mu = 0.0;
    for (int i = 0; i < 100; ++i) mu = advancePhase(mu, 2.0, 0.005);
    EXPECT_NEAR(std::fabs(mu), std::numbers::pi, 1e-9);
    for (int i = 0; i < 100; ++i) mu = advancePhase(mu, 2.0, 0.005);
    EXPECT_NEAR(mu, 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(wrapPhase(-std::numbers::pi), std::numbers::pi);  // (-pi, pi]
    EXPECT_DOUBLE_EQ(wrapPhase(3 * std::numbers::pi), std::numbers::pi);
    EXPECT_NEAR(wrapPhase(2 * std::numbers::pi + 0.1), 0.1, 1e-12);
}

TEST(CpgWaveforms, ContinuousInValueAndSlopeAtEveryPhaseBoundary) {
    for (double ds : {0.0, 0.3, 0.6, 1.0}) {
        const std::vector<double> bounds = {0.0,
                                            ds,
                                            std::numbers::pi,
                                            std::numbers::pi + ds - 2 * std::numbers::pi,
                                            -std::numbers::pi,
                                            std::numbers::pi / 2};
        for (double b : bounds) {
            expectC1At([&](double x) { return legSwing(x, ds); }, b, "legSwing");
            expectC1At([&](double x) { return legLift(x, ds); }, b, "legLift");
            if (ds > 0.0)
                expectC1At([&](double x) { return supportWeight(x, ds); }, b, "supportWeight");
        }
        // Values at the key points: foot forward at touchdown, back at lift-off, lifted mid-swing.
        EXPECT_NEAR(legSwing(0.0, ds), 1.0, 1e-12);
        EXPECT_NEAR(legSwing(std::numbers::pi + ds - 2 * std::numbers::pi, ds), -1.0, 1e-9);
        EXPECT_NEAR(legLift(0.5 * (-std::numbers::pi + ds), ds), 1.0, 1e-9);
        EXPECT_EQ(legLift(1.0, ds), 0.0);
    }
    // The two legs' support weights sum to one and switch during the double support.
    for (double mu = -std::numbers::pi; mu <= std::numbers::pi; mu += 0.01) {
        const double r = supportWeight(mu, 0.6), l = supportWeight(mu + std::numbers::pi, 0.6);
        EXPECT_NEAR(r + l, 1.0, 1e-12) << mu;
        if (mu > 0.6 && mu < std::numbers::pi) {
            EXPECT_EQ(r, 1.0);
        }
        if (mu > -std::numbers::pi + 0.6 && mu < 0) {
            EXPECT_EQ(l, 1.0);
        }
    }
}

TEST(CpgWaveforms, SwingStopAdvanceAndFlatLiftAreC1AndTheDefaultsAreTheBumpAndTheRamp) {
    const double pi = std::numbers::pi;
    for (double ds : {0.0, 0.3, 0.6}) {
        // Off at their defaults: bit for bit the plain waveforms.
        for (double phi = -pi; phi <= pi; phi += 0.013) {
            EXPECT_EQ(legSwing(phi, ds, 0.0), legSwing(phi, ds)) << phi;
            EXPECT_EQ(legLift(phi, ds, 0.5), legLift(phi, ds)) << phi;
        }
        for (double a : {0.1, 0.25, 0.5}) {
            auto sw = [&](double x) { return legSwing(x, ds, a); };
            for (double b : {0.0, ds, pi, pi + ds - 2 * pi, -a, -pi, 0.5 * pi})
                expectC1At(sw, b, "legSwing with stop advance");
            // At rest at +1 the advance before touchdown, -1 at lift-off, never beyond.
            EXPECT_NEAR(sw(-a), 1.0, 1e-12);
            EXPECT_NEAR((sw(-a + 1e-6) - sw(-a - 1e-6)) / 2e-6, 0.0, 1e-5);
            EXPECT_NEAR(sw(pi + ds - 2 * pi), -1.0, 1e-9);
            // Moving back at touchdown with the support ramp's slope.
            EXPECT_LT(sw(1e-6) - sw(-1e-6), 0.0);
            // Never ahead of +1; behind -1 after lift-off (the Hermite's dip, as the plain swing's)
            // by at most 0.02 more than the plain swing.
            double plain_min = 0.0;
            for (double phi = -pi; phi <= pi; phi += 0.01)
                plain_min = std::min(plain_min, legSwing(phi, ds));
            for (double phi = -pi; phi <= pi; phi += 0.01) {
                EXPECT_LE(sw(phi), 1.0 + 1e-12) << phi;
                EXPECT_GE(sw(phi), plain_min - 0.02) << phi;
            }
        }
        for (double r : {0.1, 0.25, 0.4}) {
            auto lf = [&](double x) { return legLift(x, ds, r); };
            const double swing_start = -pi + ds, len = pi - ds;
            for (double b : {0.0, swing_start, swing_start + r * len, -r * len, 1.0})
                expectC1At(lf, b, "legLift with a flat top");
            // Area under the lift: (1 - r) of the swing (0.5 for the bump).
            double area = 0.0, bump = 0.0;
            const double h = 1e-4;
            for (double phi = -pi; phi < pi; phi += h) {
                area += lf(phi) * h;
                bump += legLift(phi, ds) * h;
            }
            EXPECT_NEAR(area, (1.0 - r) * len, 1e-3) << r;
            EXPECT_NEAR(bump, 0.5 * len, 1e-3);
            EXPECT_EQ(lf(0.5 * (swing_start)), 1.0);
            EXPECT_EQ(lf(1.0), 0.0);
        }
    }
}

TEST(Cpg, TheLiftAnglePitchesTheLiftedLegByItsRatioOfTheLiftOnly) {
    CpgParams p;
    const CpgParams p0 = p;
    p.lift_angle_ratio = 0.75;
    Cpg with(p, legs().left, legs().right), without(p0, legs().left, legs().right);
    const GaitCommand g{0.5, 0, 0};
    const double height = p.step_height + p.step_height_grad_x * (std::sqrt(0.25 + 4e-4) - 0.02);
    for (double mu = -std::numbers::pi; mu < std::numbers::pi; mu += 0.05) {
        const auto a = with.abstractPose(mu, g, 1.0, 0, 0, {});
        const auto b = without.abstractPose(mu, g, 1.0, 0, 0, {});
        const double lift_l = legLift(mu + std::numbers::pi, p.double_support_rad);
        EXPECT_NEAR(a.left_leg.angle_y - b.left_leg.angle_y, 0.75 * height * lift_l, 1e-12) << mu;
        EXPECT_NEAR(a.left_leg.extension, b.left_leg.extension, 1e-12);
        EXPECT_NEAR(a.left_leg.foot_angle_y, b.left_leg.foot_angle_y, 1e-12);
    }
}

TEST(GaitCommand, MetricMappingRoundTrips) {
    MetricCommandMapParams p;
    const auto g = toGaitCommand(0.1, -0.05, 0.3, p);
    EXPECT_NEAR(g.x, 0.1 / p.max_forward_m_s, 1e-12);
    EXPECT_NEAR(toGaitCommand(-0.1, 0, 0, p).x, -0.1 / p.max_backward_m_s, 1e-12);
    double vx, vy, wz;
    toMetric(g, p, vx, vy, wz);
    EXPECT_NEAR(vx, 0.1, 1e-12);
    EXPECT_NEAR(vy, -0.05, 1e-12);
    EXPECT_NEAR(wz, 0.3, 1e-12);
}

TEST(GaitCommand, NormAccelerationAndJerkLimited) {
    GaitCommandLimiterParams p;
    p.max_norm = 1.0;
    p.max_acc_x_per_s = 0.5;
    p.max_acc_y_per_s = 0.4;
    p.max_acc_z_per_s = 0.8;
    p.max_jerk_per_s2 = 2.0;
    const auto n = GaitCommandLimiter::normLimited({3, 4, 0}, 1.0);
    EXPECT_NEAR(n.x, 0.6, 1e-12);
    EXPECT_NEAR(n.y, 0.8, 1e-12);
    const auto m = GaitCommandLimiter::normLimited({0.3, 0.4, 0}, 1.0);
    EXPECT_DOUBLE_EQ(m.x, 0.3);

    GaitCommandLimiter lim(p);
    const double dt = 0.005;
    GaitCommand prev{}, prev_rate{};
    for (int i = 0; i < 2000; ++i) {
        const GaitCommand target = i < 1000 ? GaitCommand{2.0, 2.0, -2.0} : GaitCommand{-0.5, 0, 0};
        const GaitCommand v = lim.update(target, dt);
        const GaitCommand r = lim.rate();
        EXPECT_LE(std::fabs(v.x - prev.x) / dt, p.max_acc_x_per_s + 1e-9);
        EXPECT_LE(std::fabs(v.y - prev.y) / dt, p.max_acc_y_per_s + 1e-9);
        EXPECT_LE(std::fabs(v.z - prev.z) / dt, p.max_acc_z_per_s + 1e-9);
        EXPECT_LE(std::fabs(r.x - prev_rate.x) / dt, p.max_jerk_per_s2 + 1e-9);
        EXPECT_LE(std::fabs(r.z - prev_rate.z) / dt, p.max_jerk_per_s2 + 1e-9);
        EXPECT_LE(v.norm(), 1.0 + 1e-3);  // per-axis braking may overshoot by a step
        prev = v;
        prev_rate = r;
        if (i == 999) {  // converged to the norm-limited target
            const double s = 1.0 / std::sqrt(12.0);
            EXPECT_NEAR(v.x, 2 * s, 1e-9);
            EXPECT_NEAR(v.z, -2 * s, 1e-9);
        }
    }
    EXPECT_NEAR(prev.x, -0.5, 1e-9);
    EXPECT_NEAR(prev.y, 0.0, 1e-9);
}

namespace {

struct Trace {
    double max_speed = 0;  // max |dq/dt|
    double max_accel = 0;  // max |d2q/dt2|, finite differences
    double max_support_rate = 0;
    bool ended_standing = false;
    double final_phase = 0;
    std::vector<double> stop_phases;  // phase at the tick that entered Stopping
};

// Start, walk omnidirectionally with command changes, stop, restart, stop; differentiating the
// commanded joint pose numerically.
Trace run(double dt) {
    CpgParams p;
    Cpg cpg(p, legs().left, legs().right);
    Trace tr;
    Eigen::VectorXd q_prev = cpg.output().joint.toVector(), qd_prev = Eigen::VectorXd::Zero(18);
    double sc_prev = cpg.output().support_coeff_right;
    CpgState st_prev = CpgState::Standing;
    const double t_end = 14.0;
    int n = 0;
    for (double t = 0; t < t_end; t += dt, ++n) {
        bool walk = true;
        GaitCommand g;
        if (t < 0.3)
            walk = false;  // standing
        else if (t < 2.5)
            g = {0.8, 0.0, 0.0};  // start into forward walking
        else if (t < 4.5)
            g = {-0.6, 0.5, 0.4};
        else if (t < 6.0)
            g = {0.0, -0.8, -0.6};
        else if (t < 8.5)
            walk = false;  // stop at a step boundary
        else if (t < 11.0)
            g = {0.3, 0.3, 0.0};  // restart
        else
            walk = false;
        const auto& o = cpg.update(walk, g, dt);
        if (o.state == CpgState::Stopping && st_prev != CpgState::Stopping)
            tr.stop_phases.push_back(o.phase_rad);
        st_prev = o.state;
        const Eigen::VectorXd q = o.joint.toVector();
        const Eigen::VectorXd qd = (q - q_prev) / dt;
        if (n > 0) tr.max_speed = std::max(tr.max_speed, qd.cwiseAbs().maxCoeff());
        if (n > 1)
            tr.max_accel = std::max(tr.max_accel, ((qd - qd_prev) / dt).cwiseAbs().maxCoeff());
        tr.max_support_rate =
            std::max(tr.max_support_rate, std::fabs(o.support_coeff_right - sc_prev) / dt);
        EXPECT_NEAR(o.support_coeff_left + o.support_coeff_right, 1.0, 1e-12);
        q_prev = q;
        qd_prev = qd;
        sc_prev = o.support_coeff_right;
    }
    tr.ended_standing = cpg.output().state == CpgState::Standing;
    tr.final_phase = cpg.output().phase_rad;
    // Standing again exactly in the halt pose.
    const Eigen::VectorXd halt = toJoint(haltPose(p.halt)).toVector();
    EXPECT_LT((cpg.output().joint.toVector() - halt).cwiseAbs().maxCoeff(), 1e-9);
    return tr;
}

}  // namespace

TEST(Cpg, PositionAndVelocityContinuousThroughStartWalkingAndStop) {
    const Trace coarse = run(1e-3);
    const Trace fine = run(2.5e-4);
    // A position jump of size dq shows as dq / dt in the speed, a velocity jump dv as dv / dt in
    // the acceleration: both would grow 4x from the coarse to the fine step. Bounded and
    // step-independent values mean C0 positions and C1 (continuous velocity) everywhere,
    // including the start/stop blends, phase boundaries and the command changes.
    EXPECT_LT(coarse.max_speed, 10.0);
    EXPECT_LT(fine.max_speed, 1.05 * coarse.max_speed + 0.05);
    EXPECT_LT(coarse.max_accel, 600.0);
    EXPECT_LT(fine.max_accel, 1.3 * coarse.max_accel + 5.0);
    EXPECT_LT(fine.max_support_rate, 1.05 * coarse.max_support_rate + 0.05);
    EXPECT_TRUE(coarse.ended_standing);
    EXPECT_TRUE(fine.ended_standing);
}

TEST(Cpg, StopsAtAStepBoundaryAndRestarts) {
    const Trace tr = run(1e-3);
    ASSERT_EQ(tr.stop_phases.size(), 2u);  // both stops
    for (double mu : tr.stop_phases) {
        const double to_boundary =
            std::min(std::fabs(mu), std::fabs(std::fabs(mu) - std::numbers::pi));
        EXPECT_LT(to_boundary, std::numbers::pi * 2.0 * 1e-3 + 1e-9) << "stop began at mu = " << mu;
    }
    EXPECT_TRUE(tr.final_phase == 0.0 || tr.final_phase == std::numbers::pi) << tr.final_phase;
}

TEST(Cpg, WaveformsMoveTheFeetTheCommandedWay) {
    CpgParams p;
    Cpg cpg(p, legs().left, legs().right);
    const auto halt = haltPose(p.halt);
    // At right touchdown (mu = 0) walking forward, the right foot is ahead of the left.
    auto a = cpg.abstractPose(0.0, {1.0, 0, 0}, 1.0, 0, 0, {});
    const auto rf = toInverse(a.right_leg, legs().right), lf = toInverse(a.left_leg, legs().left);
    EXPECT_GT(rf.foot_pos.x(), lf.foot_pos.x() + 0.05);
    // Mid-swing of the left leg (mu = pi/2 + DS/2): lifted.
    a = cpg.abstractPose(0.5 * (std::numbers::pi + p.double_support_rad), {}, 1.0, 0, 0, {});
    EXPECT_GT(toInverse(a.left_leg, legs().left).foot_pos.z(),
              toInverse(halt.left_leg, legs().left).foot_pos.z() + 0.015);
    // Sideways left: the left foot lands further left than in the halt pose, the right foot never
    // crosses inwards of its halt position (up to the small overshoot of the Hermite swing).
    for (double mu = -std::numbers::pi; mu < std::numbers::pi; mu += 0.05) {
        a = cpg.abstractPose(mu, {0, 1.0, 0}, 1.0, 0, 0, {});
        EXPECT_GE(a.left_leg.angle_x - halt.left_leg.angle_x - p.hip_swing_rad * std::sin(mu),
                  -0.1 * p.lat_swing_grad_rad);
        EXPECT_LE(a.right_leg.angle_x - halt.right_leg.angle_x - p.hip_swing_rad * std::sin(mu),
                  0.1 * p.lat_swing_grad_rad);
    }
    // Blend 0: exactly the halt pose whatever the phase and command.
    a = cpg.abstractPose(1.0, {0.5, 0.5, 0.5}, 0.0, 0, 0, {});
    EXPECT_DOUBLE_EQ(a.left_leg.angle_y, halt.left_leg.angle_y);
    EXPECT_DOUBLE_EQ(a.right_arm.angle_y, halt.right_arm.angle_y);
}

TEST(Cpg, StepOffsetChangesTheStepNotTheCommandLimiter) {
    // Walking on the spot: a sagittal step offset of +0.5 moves the feet apart like a command of
    // 0.5 would, while the limited command (and so the leaning) stays zero.
    CpgParams p;
    Cpg plain(p, legs().left, legs().right), adjusted(p, legs().left, legs().right);
    CpgFeedbackInput fb;
    fb.step_gcv_offset = {0.5, 0.0, 0.0};
    const double dt = 0.005;
    for (int i = 0; i < 400; ++i) {  // 2 s: past the start blend
        plain.update(true, {}, dt);
        adjusted.update(true, {}, dt, fb);
    }
    // Same phase; find the next right touchdown (mu crossing 0) and compare the feet there.
    for (int i = 0; i < 200 && !(adjusted.output().phase_rad >= 0.0 &&
                                 adjusted.output().phase_rad < std::numbers::pi * 2.0 * dt * 1.01);
         ++i) {
        plain.update(true, {}, dt);
        adjusted.update(true, {}, dt, fb);
    }
    const auto& a = adjusted.output();
    const auto& o = plain.output();
    EXPECT_EQ(a.gcv.x, 0.0);
    EXPECT_EQ(a.phase_rad, o.phase_rad);
    const double spread_plain = o.right_foot.foot_pos.x() - o.left_foot.foot_pos.x();
    const double spread_adj = a.right_foot.foot_pos.x() - a.left_foot.foot_pos.x();
    EXPECT_NEAR(spread_plain, 0.0, 0.005);
    EXPECT_GT(spread_adj, 0.02) << "the right foot should land ahead of the left";
}

TEST(Cpg, LateralHipAngleKeepsBothFeetOnTheGroundWithTheExtensionCompensation) {
    // Standing blend b = 1 at a double-support phase, lateral hip angle theta: the legs (and the
    // feet with them) rotate by theta about +x, so with the feet flat on the ground the trunk is
    // at Rx(-theta). Both soles must then be at the same height in the world; without the
    // compensation they differ by about 2 h sin(theta) (h: half the hip width).
    const double theta = 0.1;
    auto heightDifference = [&](bool compensate) {
        CpgParams p;
        p.hip_angle_extension_compensation = compensate;
        Cpg cpg(p, legs().left, legs().right);
        CpgFeedbackInput fb;
        fb.offsets.hip_angle_x_rad = theta;
        const auto a = cpg.abstractPose(0.0, {}, 1.0, 0, 0, fb);
        const auto lf = toInverse(a.left_leg, legs().left),
                   rf = toInverse(a.right_leg, legs().right);
        const Eigen::Matrix3d world_from_trunk =
            Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitX()).toRotationMatrix();
        return (world_from_trunk * lf.foot_pos).z() - (world_from_trunk * rf.foot_pos).z();
    };
    const double h = legs().left.geometry().hip_point_m.y();
    const double without = heightDifference(false), with = heightDifference(true);
    std::printf(
        "lateral hip angle %.2f rad: sole height difference %.2f mm without, %.3f mm with "
        "the compensation\n",
        theta, 1e3 * without, 1e3 * with);
    EXPECT_NEAR(std::abs(without), 2 * h * std::sin(theta), 0.002);
    EXPECT_LT(std::abs(with), 0.0005);
}

namespace {
// A plain and a virtual-sloped CPG side by side walking forward: 2 s to get past the start
// blend, then one gait cycle; check(mu, dz_right, dz_left) gets each tick's phase and the sloped
// minus plain foot heights (m).
template <class Check>
void forEachTickOfASlopedCycle(const CpgParams& p, const CpgFeedbackInput& fb, Check check) {
    Cpg plain(p, legs().left, legs().right), sloped(p, legs().left, legs().right);
    const double dt = 0.005;
    const GaitCommand forward{0.5, 0.0, 0.0};
    for (int i = 0; i < 400; ++i) {
        plain.update(true, forward, dt);
        sloped.update(true, forward, dt, fb);
    }
    for (int i = 0; i < 200; ++i) {
        const auto& a = sloped.update(true, forward, dt, fb);
        const auto& o = plain.update(true, forward, dt);
        ASSERT_EQ(a.phase_rad, o.phase_rad);
        ASSERT_EQ(a.blend, 1.0);
        check(a.phase_rad, a.right_foot.foot_pos.z() - o.right_foot.foot_pos.z(),
              a.left_foot.foot_pos.z() - o.left_foot.foot_pos.z());
    }
}
}  // namespace

TEST(Cpg, VirtualSlopeOnTheSwingLegOnlyKeepsTheSupportLevel) {
    // swing_leg_only: a foot is raised by (1 - w) 0.5 (S + 1) h (w its support weight), so it
    // reaches the touchdown end h high, comes down to nominal over the double support as it takes
    // weight, and the single-support leg is never moved; continuous at every phase.
    const CpgParams p;
    CpgFeedbackInput fb;
    const double h = 0.01;
    fb.virtual_slope.height_gradient_m = h;
    fb.virtual_slope.swing_leg_only = true;
    int single_support_ticks = 0, touchdowns = 0;
    double prev_dz_r = NAN, max_jump = 0.0;
    forEachTickOfASlopedCycle(p, fb, [&](double mu, double dz_r, double dz_l) {
        const double ds = p.double_support_rad;
        for (int leg = 0; leg < 2; ++leg) {
            const double phi = leg == 0 ? mu : mu + std::numbers::pi;
            const double s = std::clamp(legSwing(phi, ds), -1.0, 1.0);
            const double w = supportWeight(phi, ds);
            const double dz = leg == 0 ? dz_r : dz_l;
            EXPECT_NEAR(dz, (1.0 - w) * 0.5 * (s + 1.0) * h, 1e-12) << "mu " << mu;
            if (w == 1.0) {
                EXPECT_NEAR(dz, 0.0, 1e-12);
                ++single_support_ticks;
            }
        }
        if (std::abs(mu) < 0.02) {  // right touchdown: the right foot still h high
            EXPECT_NEAR(dz_r, h, 2e-4);
            ++touchdowns;
        }
        if (!std::isnan(prev_dz_r)) max_jump = std::max(max_jump, std::abs(dz_r - prev_dz_r));
        prev_dz_r = dz_r;
    });
    EXPECT_GE(touchdowns, 1);
    EXPECT_GT(single_support_ticks, 50);
    EXPECT_LT(max_jump, 0.1 * h);  // 5 ms ticks at 2 steps/s: no step in the offset
}

TEST(Cpg, VirtualSlopeLiftsTheFeetTowardsTheTouchdownEndOnly) {
    // Virtual slope (§V-E) h > 0 walking forward: each foot is raised by 0.5 (S + 1) h over the
    // plain gait (S its sagittal swing, held to [-1, 1] where the Hermite swing overshoots), h at
    // the touchdown end of the swing, never lowered.
    const CpgParams p;
    CpgFeedbackInput fb;
    const double h = 0.01;
    fb.virtual_slope.height_gradient_m = h;
    int checked = 0;
    forEachTickOfASlopedCycle(p, fb, [&](double mu, double dz_r, double dz_l) {
        const double s_r = std::clamp(legSwing(mu, p.double_support_rad), -1.0, 1.0);
        const double s_l =
            std::clamp(legSwing(mu + std::numbers::pi, p.double_support_rad), -1.0, 1.0);
        EXPECT_NEAR(dz_r, 0.5 * (s_r + 1.0) * h, 1e-12) << "mu " << mu;
        EXPECT_NEAR(dz_l, 0.5 * (s_l + 1.0) * h, 1e-12) << "mu " << mu;
        EXPECT_GE(std::min(dz_r, dz_l), -1e-12);
        if (std::abs(mu) < 0.02) {  // right touchdown: right foot raised by h
            EXPECT_NEAR(dz_r, h, 1e-4);
            ++checked;
        }
    });
    EXPECT_GE(checked, 1);
}

TEST(Cpg, TheLegLeadingTheMotionStepsFirstButACommandTrimDoesNotChooseIt) {
    // Left leg first: from mu = 0; right leg first: from mu = pi (wrapped to -pi + dmu).
    const double dt = 0.005, dmu = std::numbers::pi * 2.0 * dt;
    auto first = [&](const GaitCommand& target) {
        Cpg cpg(CpgParams{}, legs().left, legs().right);
        return cpg.update(true, target, dt).phase_rad;
    };
    EXPECT_NEAR(first({0.5, 0, 0}), dmu, 1e-12);
    EXPECT_NEAR(first({0, -0.5, 0}), -std::numbers::pi + dmu, 1e-12);  // stepping right
    EXPECT_NEAR(first({0, 0, -0.5}), -std::numbers::pi + dmu, 1e-12);  // turning right
    // Walking backward with the command map's yaw trim (v_g.z -0.02): still the left leg.
    EXPECT_NEAR(first({-0.6, 0, -0.02}), dmu, 1e-12);
    EXPECT_NEAR(first({0.5, -0.03, 0}), dmu, 1e-12);
}
