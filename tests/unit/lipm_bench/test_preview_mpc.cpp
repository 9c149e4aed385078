// The preview MPC of the step-timing paper's reference [13] (Herdt et al., point contact):
// its prediction is the exact LIPM, it keeps stepping in place and tracks a velocity reference
// forward within the step bounds, and it respects the bounds after a push.
#include <gtest/gtest.h>

#include <cmath>

#include "stride/lipm_bench/simulation.hpp"
#include "stride/planning/preview_mpc.hpp"

namespace lb = stride::lipm_bench;
namespace sp = stride::planning;

namespace {

lb::LipmSimParams mpcWalk(const Eigen::Vector2d& v, double duration_s) {
    lb::LipmSimParams p;
    p.stepping = lb::Stepping::kPreviewMpc;
    p.velocity_m_s = v;
    p.duration_s = duration_s;
    p.planner.swing.enabled = false;
    return p;
}

}  // namespace

TEST(PreviewMpc, PredictionIsTheExactLipmOnThePlannedFootsteps) {
    const double w = sp::LipmParams{}.omega();
    sp::PreviewMpc mpc({}, sp::StepLimits{}, w);
    for (const double t : {0.0, 0.13, 0.42, 0.49}) {
        sp::PreviewMpcInput in;
        in.time_in_step_s = t;
        in.step_duration_s = 0.5;
        in.com_local.com_m = {0.03, -0.08};
        in.com_local.com_velocity_m_s = {0.4, 0.25};
        in.stance = stride::common::Side::kLeft;
        const sp::PreviewMpcResult& r = mpc.solve(in);
        ASSERT_EQ(r.status, stride::math::QpStatus::kOptimal);
        // Steps start at 0.5 - t, then every 0.5 s, within 1.6 s.
        const int m = static_cast<int>(r.footsteps_m.size());
        EXPECT_EQ(m, t > 0.4 + 1e-9 ? 4 : 3) << t;
        EXPECT_EQ(r.num_variables, 2 * m);
        // Integrate the LIPM sample by sample on the planned feet and compare the velocities.
        sp::LipmState s = in.com_local;
        double now = 0.0;
        for (int i = 1; i <= 16; ++i) {
            const double ti = 0.1 * i;
            while (now < ti - 1e-12) {
                const int foot =
                    now < 0.5 - t - 1e-12
                        ? 0
                        : 1 + static_cast<int>(std::floor((now - (0.5 - t)) / 0.5 + 1e-9));
                const double next_switch = foot == 0 ? 0.5 - t : (0.5 - t) + foot * 0.5;
                const double te = std::min(ti, next_switch);
                const Eigen::Vector2d cop =
                    foot == 0 ? Eigen::Vector2d::Zero() : r.footsteps_m[foot - 1];
                s = sp::integrateLipm(s, cop, w, te - now);
                now = te;
            }
            EXPECT_LT((mpc.predictedVelocity(i) - s.com_velocity_m_s).norm(), 1e-9)
                << "t " << t << " sample " << i;
        }
    }
}

TEST(PreviewMpc, StepsInPlaceAndTracksAVelocityWithinTheBounds) {
    // In place: no fall, alternating feet within Table I, a periodic gait at the end.
    const lb::SimResult still = lb::runLipmWalk(mpcWalk({0.0, 0.0}, 8.0));
    EXPECT_FALSE(still.fallen);
    EXPECT_EQ(still.qp_failures, 0);
    ASSERT_GE(still.steps.size(), 14u);
    for (const auto& s : still.steps) {
        EXPECT_NEAR(s.duration_s, 0.5, 1e-9);  // fixed timing
        const double uy =
            s.landing_local_m.y() * (s.stance == stride::common::Side::kLeft ? -1.0 : 1.0);
        EXPECT_GE(uy, 0.1 - 1e-9);
        EXPECT_LE(uy, 0.4 + 1e-9);
    }
    const auto& a = still.steps[still.steps.size() - 3];
    const auto& b = still.steps[still.steps.size() - 1];
    EXPECT_LT((a.realised_offset_m - b.realised_offset_m).norm(), 1e-3) << "not periodic";
    EXPECT_LE(still.mpc_max_variables, 8);
    EXPECT_GE(still.mpc_max_variables, 6);

    // Walking at 0.3 m/s forward: the average velocity over the last 4 steps follows the
    // reference (Herdt's velocity tracking). Measured finding, not asserted: a lateral reference
    // is tracked poorly with point feet (0.05 m/s left gives 0.013 m/s): the velocity cost prefers
    // the narrowest sway (steps at W_min) over the mean drift, which Herdt's ZMP freedom inside the
    // foot would supply.
    lb::LipmSimParams p = mpcWalk({0.3, 0.0}, 8.0);
    p.record_samples = true;
    const lb::SimResult walk = lb::runLipmWalk(p);
    EXPECT_FALSE(walk.fallen);
    ASSERT_GE(walk.steps.size(), 6u);
    const auto& first = walk.steps[walk.steps.size() - 5];
    const auto& last = walk.steps[walk.steps.size() - 1];
    const double T = last.start_time_s - first.start_time_s;
    const Eigen::Vector2d v = (last.stance_m - first.stance_m) / T;
    EXPECT_NEAR(v.x(), 0.3, 0.03);
    EXPECT_NEAR(v.y(), 0.0, 0.02);
}

TEST(PreviewMpc, KeepsItsStepsWithinTheBoundsAfterAPush) {
    lb::LipmSimParams p = mpcWalk({0.0, 0.0}, 4.0);
    p.push.enabled = true;
    p.push.start_step = 2;
    p.push.force_n = {0.0, -400.0};  // to the right, at the start of a left stance
    const lb::SimResult r = lb::runLipmWalk(p);
    EXPECT_EQ(r.qp_failures, 0);
    bool at_bound = false;
    for (const auto& s : r.steps) {
        EXPECT_GE(s.landing_local_m.x(), -0.5 - 1e-9);
        EXPECT_LE(s.landing_local_m.x(), 0.5 + 1e-9);
        const double uy =
            s.landing_local_m.y() * (s.stance == stride::common::Side::kLeft ? -1.0 : 1.0);
        EXPECT_GE(uy, 0.1 - 1e-9);
        EXPECT_LE(uy, 0.4 + 1e-9);
        at_bound |= s.hits.width_at_max;
    }
    EXPECT_TRUE(at_bound) << "a 400 N push should drive a step to W_max";
}
