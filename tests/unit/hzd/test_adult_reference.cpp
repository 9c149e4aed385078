// The committed reference gait of the adult robot (config/robots/adult/reference_gait.txt, made by
// tools/hzd_reference): periodic through the impact map (eq. 7), ZMP inside the sole, θ monotone
// (eq. 8), swing foot flat at the impact; and a periodic orbit of the proposed law on the rigid
// flat-foot model.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cstdio>
#include <cstdlib>

#include "stride/hzd/gait_evaluator.hpp"
#include "stride/hzd/hybrid_walker.hpp"
#include "stride/hzd/zmp_controller.hpp"

namespace stride::hzd {
namespace {

const std::string kDir = std::string(STRIDE_SOURCE_DIR) + "/config/robots/adult/";

struct Adult {
    model::RobotModel model = model::RobotModel::fromUrdfFile(kDir + "robot.urdf");
    BipedRoles roles{model, LegNames::withPrefix("left_"), LegNames::withPrefix("right_")};
    ReferenceGait ref = ReferenceGait::readFile(kDir + "reference_gait.txt");
    SoleGeometry sole = soleOf(robot::loadRobotYaml(kDir + "robot.yaml").body);
};

const Adult& adult() {
    static const Adult a;
    return a;
}

// robot.yaml's foot box (0.207 x 0.08 m, centre 0.02 m ahead of the ankle, sole 0.05925 m below
// it) is the sole every controller and tool uses.
TEST(AdultReference, TheSoleIsRobotYamlsFootBox) {
    const SoleGeometry s = adult().sole;
    EXPECT_NEAR(s.x_min_m, -0.0835, 1e-12);
    EXPECT_NEAR(s.x_max_m, 0.1235, 1e-12);
    EXPECT_NEAR(s.y_min_m, -0.04, 1e-12);
    EXPECT_NEAR(s.y_max_m, 0.04, 1e-12);
    EXPECT_NEAR(s.height_m, 0.05925, 1e-12);
}

TEST(AdultReference, PeriodicZmpInSoleMonotoneThetaFlatImpact) {
    const Adult& a = adult();
    ASSERT_EQ(a.ref.jointNames(), a.model.jointNames());
    GaitEvaluator ev(a.model, a.roles, a.sole, a.model.linkIndex("trunk"));
    GaitImpact imp;
    ev.impact(a.ref.alpha(), a.ref.duration(), imp);
    EXPECT_LT(imp.position_residual.norm(), 1e-12);          // q⁺ = E q⁻
    EXPECT_LT(imp.velocity_residual.norm(), 1e-4);           // q̇⁺ = E I(q⁻) q̇⁻ (rad/s)
    EXPECT_GT(imp.impact.impulse_ns.z(), 0.0);               // the ground pushes
    EXPECT_GE(imp.impact.old_foot_velocity_m_s.z(), -1e-6);  // the old stance foot lifts
    GaitSample s;
    const int K = 801;
    for (int k = 0; k < K; ++k) {
        ev.sample(a.ref.alpha(), a.ref.duration(), static_cast<double>(k) / (K - 1), s);
        EXPECT_GT(s.theta_rate, 0.0) << s.s;          // monotone θ
        EXPECT_GT(s.wrench.force_n.z(), 0.0) << s.s;  // foot pressed
        EXPECT_GT(a.sole.margin(s.zmp), 0.0) << s.s;  // ZMP inside the sole
        // The stored ZMP^d(θ) is the model's ZMP of the reference motion.
        EXPECT_NEAR((a.ref.zmpAt(s.theta) - s.zmp).norm(), 0.0, 2e-3) << s.s;
        if (k > 0 && k < K - 1) {
            EXPECT_GT(s.swing_lowest_corner_m, -1e-3) << s.s;
        }
    }
    ev.sample(a.ref.alpha(), a.ref.duration(), 1.0, s);
    EXPECT_LT(s.swing_rpy_rad.head<2>().norm(), 1e-5);  // flat at the impact
    EXPECT_LT(s.swing_corner_heights_m.cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_GT(s.swing_position_m.x(), 0.1);  // forward
}

// GaitSample's swing sole twist (what the foot brings into the impact; stride-hzd-reference's
// --touchdown-* rows bound it at s = 1) against central differences in s of the swing sole's
// position and of the swing foot's orientation, along the committed reference and near touchdown.
TEST(AdultReference, SwingSoleTwistMatchesDifferencesOfItsPose) {
    const Adult& a = adult();
    GaitEvaluator ev(a.model, a.roles, a.sole, a.model.linkIndex("trunk"));
    const StanceRoles& r = a.roles.roles(stride::common::Side::kLeft);
    const double T = a.ref.duration(), h = 1e-5;
    const auto rotation = [&](double s) {
        GaitSample g;
        ev.sample(a.ref.alpha(), T, s, g);
        return Eigen::Matrix3d(
            a.model.linkPose(g.q, r.swing_foot_link, r.stance_foot_link).linear());
    };
    for (double s : {0.05, 0.2, 0.35, 0.5, 0.65, 0.8, 0.95, 0.999}) {
        GaitSample c, p, m;
        ev.sample(a.ref.alpha(), T, s, c);
        ev.sample(a.ref.alpha(), T, s + h, p);
        ev.sample(a.ref.alpha(), T, s - h, m);
        const Eigen::Vector3d v = (p.swing_position_m - m.swing_position_m) / (2 * h * T);
        const Eigen::AngleAxisd d(rotation(s + h) * rotation(s - h).transpose());
        const Eigen::Vector3d w = d.axis() * d.angle() / (2 * h * T);
        EXPECT_LT((c.swing_velocity_m_s - v).norm(), 1e-6 * (1.0 + v.norm())) << s;
        EXPECT_LT((c.swing_angular_velocity_rad_s - w).norm(), 1e-6 * (1.0 + w.norm())) << s;
    }
}

// Started exactly on the reference, the proposed law (default M1) on the rigid flat-foot model
// repeats it: 10 steps, the state at the Poincaré section within a small bound of the
// reference's, the ZMP at ZMP^d (inside the sole) every tick. The errors do not shrink to zero:
// the torque held over 0.25 ms ticks makes a sampled closed loop with its own nearby orbit
// (T ≈ 0.407 s instead of 0.400 s); the continuous-time law's fixed point is within 2e-4 of the
// reference's (test_poincare_map). STRIDE_HZD_M1="j value" runs another M1 by hand.
TEST(AdultReference, ProposedLawRepeatsTheReferenceOnTheRigidModel) {
    const Adult& a = adult();
    ZmpControllerParams params;
    if (const char* env = std::getenv("STRIDE_HZD_M1")) {
        int j = 0;
        double v = 0.0;
        if (std::sscanf(env, "%d %lf", &j, &v) == 2 && j >= 1 && j <= 10) {
            params.partial_joint.m1.assign(10, 0.0);
            params.partial_joint.m1[static_cast<size_t>(j - 1)] = v;
        }
    }
    const int steps = 10;
    ZmpController ctl(a.model, a.roles, a.ref, a.sole.height_m, params);
    // 0.25 ms ticks: at 1 ms the zero-order-held torque alone leaves 1.7e-4 rad of q2 error at the
    // first section (1.4e-6 at 0.25 ms), which the unactuated-like q2 / θ dynamics keep.
    HybridWalkerParams wp;
    wp.control_period_s = 0.00025;
    if (const char* env = std::getenv("STRIDE_HZD_PERIOD_S")) wp.control_period_s = std::atof(env);
    HybridWalker walker(a.model, a.roles, a.ref, a.sole, wp);
    TimeSample t0;
    a.ref.atPhase(0.0, t0);
    double worst_zmp_error = 0.0;
    const auto records = walker.run(t0.q, t0.qd, stride::common::Side::kLeft, steps,
                                    [&](const HybridState& st, Eigen::VectorXd& tau) {
                                        ZmpController::Input in;
                                        in.q = st.q;
                                        in.qd = st.qd;
                                        in.stance = st.stance;
                                        in.step_started = st.step_started;
                                        const auto& out = ctl.step(in);
                                        tau = out.tau;
                                        worst_zmp_error = std::max(
                                            worst_zmp_error, (out.zmp - out.zmp_desired).norm());
                                        return out.status == ZmpControlStatus::kOk;
                                    });
    const double theta_s = a.ref.thetaSection();
    const int q2 = a.roles.roles(stride::common::Side::kLeft).q2;
    ReferenceSample ref_s;
    a.ref.atTheta(theta_s, stride::common::Side::kLeft, a.roles.legExchange(), ref_s);
    for (const HybridStepRecord& r : records) {
        if (!r.reached_section) continue;
        std::printf(
            "step %s: T %.3f s, q2 err %+.2e rad, q2dot err %+.2e rad/s, thetadot err "
            "%+.2e rad/s, min ZMP margin %.4f m\n",
            r.stance == stride::common::Side::kLeft ? "L" : "R", r.duration_s,
            r.q_section[q2] - ref_s.h[q2], r.qd_section[q2] - ref_s.dh[q2] * r.theta_rate_section,
            r.theta_rate_section - ref_s.theta_rate_nom, r.min_zmp_margin_m);
    }
    ASSERT_EQ(records.size(), 10u);
    const HybridStepRecord& first = records.front();
    ASSERT_TRUE(first.reached_section);
    EXPECT_NEAR(first.q_section[q2], ref_s.h[q2], 1e-5);
    EXPECT_NEAR(first.theta_rate_section, ref_s.theta_rate_nom, 1e-3);
    EXPECT_NEAR(first.duration_s, a.ref.duration(), 1e-3);
    if (std::getenv("STRIDE_HZD_M1")) return;  // hand run: print only
    for (const HybridStepRecord& r : records) {
        ASSERT_TRUE(r.reached_section);
        EXPECT_NEAR(r.q_section[q2], ref_s.h[q2], 2e-3);
        EXPECT_NEAR(r.qd_section[q2], ref_s.dh[q2] * r.theta_rate_section, 2e-2);
        EXPECT_NEAR(r.theta_rate_section, ref_s.theta_rate_nom, 2e-2);
        EXPECT_NEAR(r.duration_s, a.ref.duration(), 0.015);
        EXPECT_GT(r.min_zmp_margin_m, 0.015);  // the reference's own margin is 21 mm
    }
    EXPECT_LT(worst_zmp_error, 1e-6);  // eq. (10) on the model, every tick
}

}  // namespace
}  // namespace stride::hzd
