// Stage 2 QP, eq. (11)–(14).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stride/planning/lipm.hpp"
#include "stride/planning/step_adaptation.hpp"

namespace sp = stride::planning;

namespace {

const double kW = sp::LipmParams{}.omega();

// DCM of the undisturbed gait at step time t, stance frame: ξ(t) = (u_nom + b_nom)/τ_nom e^{ωt}.
Eigen::Vector2d nominalDcm(const sp::NominalStep& n, double t) {
    return (n.landing_m + n.dcm_offset_m) / n.tau * std::exp(kW * t);
}

void expectConstraints(const sp::StepAdaptationResult& r, const sp::StepAdaptationInput& in,
                       const sp::StepLimits& lim, double margin) {
    ASSERT_EQ(r.status, stride::math::QpStatus::kOptimal);
    const double tol = 1e-9;
    EXPECT_GE(r.landing_local_m.x(), lim.step_length_min_m - tol);
    EXPECT_LE(r.landing_local_m.x(), lim.step_length_max_m + tol);
    const double side = in.stance == stride::common::Side::kLeft ? -1.0 : 1.0;
    EXPECT_GE(side * r.landing_local_m.y(), lim.step_width_min_m - tol);
    EXPECT_LE(side * r.landing_local_m.y(), lim.step_width_max_m + tol);
    EXPECT_GE(r.step_duration_s, lim.step_duration_min_s - tol);
    EXPECT_GE(r.step_duration_s, in.time_in_step_s + margin - tol);  // never in the past
    if (!r.duration_overdue) {
        EXPECT_LE(r.step_duration_s, lim.step_duration_max_s + tol);
    }
    // eq. (13): u_T + b = ξ_T predicted by the LIPM from the measured DCM.
    const Eigen::Vector2d xi_T =
        in.dcm_local_m * std::exp(kW * (r.step_duration_s - in.time_in_step_s));
    EXPECT_LT((r.landing_local_m + r.dcm_offset_m - xi_T).norm(), 1e-9 * (1 + xi_T.norm()));
    EXPECT_NEAR(r.time_to_touchdown_s, r.step_duration_s - in.time_in_step_s, 1e-12);
}

}  // namespace

TEST(StepAdaptation, UndisturbedReturnsNominal) {
    sp::NominalStepParams np;
    sp::StepAdaptationParams ap;
    for (bool timing : {true, false}) {
        ap.timing_adaptation_enabled = timing;
        sp::StepAdaptationQp qp(ap, np.limits, kW);
        for (const Eigen::Vector2d& v : {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 0.0),
                                         Eigen::Vector2d(0.5, 0.1), Eigen::Vector2d(-0.4, -0.05)}) {
            for (stride::common::Side stance :
                 {stride::common::Side::kLeft, stride::common::Side::kRight}) {
                const sp::NominalStep n = sp::computeNominalStep(np, kW, v, stance);
                for (double frac : {0.0, 0.2, 0.5, 0.8}) {
                    sp::StepAdaptationInput in;
                    in.time_in_step_s = frac * n.duration_s;
                    in.dcm_local_m = nominalDcm(n, in.time_in_step_s);
                    in.stance = stance;
                    in.nominal = n;
                    const sp::StepAdaptationResult& r = qp.solve(in);
                    ASSERT_EQ(r.status, stride::math::QpStatus::kOptimal);
                    EXPECT_LT((r.landing_local_m - n.landing_m).norm(), 1e-9);
                    EXPECT_NEAR(r.step_duration_s, n.duration_s, 1e-9);
                    EXPECT_LT((r.dcm_offset_m - n.dcm_offset_m).norm(), 1e-9);
                    EXPECT_TRUE(r.nominal_offset_met);
                    EXPECT_FALSE(r.duration_overdue);
                }
            }
        }
    }
}

TEST(StepAdaptation, ConstraintsHoldUnderRandomDisturbances) {
    sp::NominalStepParams np;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    int shortened = 0, offset_missed = 0;
    for (bool timing : {true, false}) {
        sp::StepAdaptationParams ap;
        ap.timing_adaptation_enabled = timing;
        sp::StepAdaptationQp qp(ap, np.limits, kW);
        for (int trial = 0; trial < 5000; ++trial) {
            const Eigen::Vector2d v(1.2 * U(rng), 0.3 * U(rng));
            const stride::common::Side stance =
                U(rng) > 0 ? stride::common::Side::kLeft : stride::common::Side::kRight;
            const sp::NominalStep n = sp::computeNominalStep(np, kW, v, stance);
            sp::StepAdaptationInput in;
            in.time_in_step_s = 0.9 * (0.5 + 0.5 * U(rng));  // up to 0.9 s: also overdue steps
            in.dcm_local_m = nominalDcm(n, std::min(in.time_in_step_s, n.duration_s)) +
                             0.4 * Eigen::Vector2d(U(rng), U(rng));
            in.stance = stance;
            in.nominal = n;
            const sp::StepAdaptationResult& r = qp.solve(in);
            expectConstraints(r, in, np.limits, ap.min_time_to_touchdown_s);
            if (!timing) {
                EXPECT_NEAR(r.step_duration_s,
                            std::max(n.duration_s, in.time_in_step_s + ap.min_time_to_touchdown_s),
                            1e-9);
            }
            shortened += timing && r.step_duration_s < n.duration_s - 1e-6;
            offset_missed += !r.nominal_offset_met;
        }
    }
    EXPECT_GT(shortened, 100);
    EXPECT_GT(offset_missed, 100);
}

TEST(StepAdaptation, TauLowerBoundLateInStep) {
    sp::NominalStepParams np;
    sp::StepAdaptationParams ap;
    sp::StepAdaptationQp qp(ap, np.limits, kW);
    const sp::NominalStep n =
        sp::computeNominalStep(np, kW, {1.0, 0.0}, stride::common::Side::kLeft);
    // A large DCM error asks for an immediate step; late in the step the earliest landing is
    // t + margin, never earlier.
    for (double t : {0.1, 0.25, 0.3, 0.34, 0.5, 0.79}) {
        sp::StepAdaptationInput in;
        in.time_in_step_s = t;
        in.dcm_local_m = nominalDcm(n, std::min(t, n.duration_s)) + Eigen::Vector2d(0.0, -0.3);
        in.stance = stride::common::Side::kLeft;
        in.nominal = n;
        const sp::StepAdaptationResult& r = qp.solve(in);
        expectConstraints(r, in, np.limits, ap.min_time_to_touchdown_s);
        EXPECT_GE(r.step_duration_s, t + ap.min_time_to_touchdown_s - 1e-12);
        if (t + ap.min_time_to_touchdown_s > np.limits.step_duration_min_s) {
            EXPECT_NEAR(r.step_duration_s, t + ap.min_time_to_touchdown_s, 1e-9) << t;
            EXPECT_TRUE(r.duration_at_elapsed);
        } else {
            EXPECT_TRUE(r.duration_at_min);
        }
    }
    // A touchdown already planned less than one margin ahead is not postponed by the margin
    // (1 kHz control with a 5 ms margin would otherwise never land).
    {
        sp::StepAdaptationInput late;
        late.time_in_step_s = 0.347;
        late.previous_step_duration_s = 0.35;
        late.dcm_local_m = nominalDcm(n, 0.347);
        late.stance = stride::common::Side::kLeft;
        late.nominal = n;
        const sp::StepAdaptationResult& rl = qp.solve(late);
        EXPECT_NEAR(rl.step_duration_s, 0.35, 1e-9);
        late.previous_step_duration_s = -1.0;  // without the previous plan: t + margin
        EXPECT_NEAR(qp.solve(late).step_duration_s, 0.352, 1e-9);
    }
    // Past T_max: the upper bound is lifted, landing as soon as possible, flagged.
    sp::StepAdaptationInput in;
    in.time_in_step_s = 0.85;
    in.dcm_local_m = Eigen::Vector2d(0.3, 0.05);
    in.stance = stride::common::Side::kLeft;
    in.nominal = n;
    const sp::StepAdaptationResult& r = qp.solve(in);
    EXPECT_TRUE(r.duration_overdue);
    EXPECT_NEAR(r.step_duration_s, 0.85 + ap.min_time_to_touchdown_s, 1e-9);
}

TEST(StepAdaptation, PushTowardsSwingSideStepsFasterAndWider) {
    sp::NominalStepParams np;
    sp::StepAdaptationParams ap;
    sp::StepAdaptationQp qp(ap, np.limits, kW);
    const sp::NominalStep n =
        sp::computeNominalStep(np, kW, {1.0, 0.0}, stride::common::Side::kLeft);
    sp::StepAdaptationInput in;
    in.time_in_step_s = 0.1;
    in.stance = stride::common::Side::kLeft;
    in.nominal = n;
    in.dcm_local_m = nominalDcm(n, 0.1) + Eigen::Vector2d(0.0, -0.2);  // pushed right
    const sp::StepAdaptationResult r = qp.solve(in);
    EXPECT_LT(r.step_duration_s, n.duration_s - 0.05);
    EXPECT_LT(r.landing_local_m.y(), n.landing_m.y() - 0.05);
    // Fixed timing: the same push drives the landing point to the W_max bound and the offset
    // cannot be met.
    sp::StepAdaptationParams fixed = ap;
    fixed.timing_adaptation_enabled = false;
    sp::StepAdaptationQp qpf(fixed, np.limits, kW);
    const sp::StepAdaptationResult rf = qpf.solve(in);
    EXPECT_TRUE(rf.width_at_max);
    EXPECT_FALSE(rf.nominal_offset_met);
    EXPECT_NEAR(rf.step_duration_s, n.duration_s, 1e-12);
    // Pushed towards the stance side (left, left stance): the foot cannot cross: W_min.
    in.dcm_local_m = nominalDcm(n, 0.1) + Eigen::Vector2d(0.0, 0.3);
    const sp::StepAdaptationResult rl = qp.solve(in);
    EXPECT_TRUE(rl.width_at_min);
    EXPECT_FALSE(rl.nominal_offset_met);
}

TEST(StepAdaptation, InvalidMeasurementFallsBackToNominal) {
    sp::NominalStepParams np;
    sp::StepAdaptationQp qp({}, np.limits, kW);
    const sp::NominalStep n =
        sp::computeNominalStep(np, kW, {1.0, 0.0}, stride::common::Side::kRight);
    sp::StepAdaptationInput in;
    in.time_in_step_s = 0.1;
    in.dcm_local_m = Eigen::Vector2d(std::nan(""), 0.0);
    in.stance = stride::common::Side::kRight;
    in.nominal = n;
    const sp::StepAdaptationResult& r = qp.solve(in);
    EXPECT_EQ(r.status, stride::math::QpStatus::kInvalidInput);
    EXPECT_TRUE(r.fallback_used);
    EXPECT_NEAR(r.step_duration_s, n.duration_s, 1e-12);
    EXPECT_LT((r.landing_local_m - n.landing_m).norm(), 1e-12);
}

TEST(StepAdaptation, LocationAdaptationDisabledKeepsNominalLanding) {
    sp::NominalStepParams np;
    sp::StepAdaptationParams ap;
    ap.location_adaptation_enabled = false;
    sp::StepAdaptationQp qp(ap, np.limits, kW);
    const sp::NominalStep n =
        sp::computeNominalStep(np, kW, {0.5, 0.0}, stride::common::Side::kLeft);
    sp::StepAdaptationInput in;
    in.time_in_step_s = 0.05;
    in.stance = stride::common::Side::kLeft;
    in.nominal = n;
    in.dcm_local_m = nominalDcm(n, 0.05) + Eigen::Vector2d(0.1, -0.1);
    const sp::StepAdaptationResult& r = qp.solve(in);
    EXPECT_LT((r.landing_local_m - n.landing_m).norm(), 1e-9);
}
