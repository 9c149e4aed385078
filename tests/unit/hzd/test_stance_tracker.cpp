// StanceTracker (the stance switch at the kinematic touchdown) and stepStartState (the start on
// the reference with the S9 errors) on the adult robot's committed reference gait.
#include <gtest/gtest.h>

#include "stride/hzd/stance_tracker.hpp"
#include "stride/hzd/step_start_state.hpp"

namespace stride::hzd {
namespace {

const std::string kDir = std::string(STRIDE_SOURCE_DIR) + "/config/robots/adult/";

struct Adult {
    ReferenceGait ref = ReferenceGait::readFile(kDir + "reference_gait.txt");
    model::RobotModel model =
        model::RobotModel::fromUrdfFile(kDir + "robot.urdf", ref.jointNames());
    BipedRoles roles{model, LegNames::withPrefix("left_"), LegNames::withPrefix("right_")};
    SoleGeometry sole = soleOf(robot::loadRobotYaml(kDir + "robot.yaml").body);
};

const Adult& adult() {
    static const Adult a;
    return a;
}

// Along the reference's own step (left stance, s = 0 .. 1, then the right step mirrored): the start
// with both feet down picks the front foot, no switch before mid-step, the switch to the right leg
// at the touchdown (s = 1, flat swing sole), and the next touchdown back to the left.
TEST(StanceTracker, SwitchesAtTheReferencesTouchdownsAndStartsOnTheFrontFoot) {
    const Adult& a = adult();
    StanceTrackerParams p;
    p.touchdown_height_m = 1e-3;  // the reference's sole only reaches the floor (no penetration)
    p.impact_duration_s = 0.0;
    StanceTracker tr(a.model, a.roles, a.ref, a.sole, p);
    const double T = a.ref.duration();
    TimeSample ts;
    StanceTracker::Input in;
    in.contact_left = in.contact_right = true;
    in.estimator_stance =
        stride::common::Side::kRight;  // the estimator's guess in double support: ignored
    int switches = 0;
    double switch_s = -1.0;
    for (int step = 0; step < 2; ++step) {
        for (int k = 0; k <= 400; ++k) {
            const double s = k / 400.0;
            a.ref.atPhase(s, ts);
            in.q = step == 0 ? ts.q : Eigen::VectorXd(a.roles.legExchange() * ts.q);
            in.t_s = (step + s) * T + 1e-4 * step;
            const auto& out = tr.step(in);
            if (step == 0 && k == 0) {
                EXPECT_TRUE(out.step_started);
                EXPECT_EQ(out.cause, StanceSwitch::kStart);
                EXPECT_EQ(out.stance, stride::common::Side::kLeft);
            }
            in.contact_left = in.contact_right = false;
            if (out.cause == StanceSwitch::kTouchdown) {
                ++switches;
                switch_s = s;
                EXPECT_EQ(out.stance,
                          step == 0 ? stride::common::Side::kRight : stride::common::Side::kLeft);
                EXPECT_EQ(out.steps, step + 1);
            }
        }
        EXPECT_EQ(switches, step + 1);
        EXPECT_GT(switch_s, 0.99);  // at the touchdown, not before
    }
}

TEST(StepStartState, OnTheReferenceAndWithTheS9ErrorsBothFeetStayFlat) {
    const Adult& a = adult();
    TimeSample t0;
    a.ref.atPhase(0.0, t0);
    const auto exact = stepStartState(a.model, a.roles, a.ref, {});
    EXPECT_LT((exact.q - t0.q).norm(), 1e-12);
    EXPECT_LT((exact.qd - t0.qd).norm(), 1e-12);
    const StepStartErrors e{0.01, 0.01, 0.01};
    const auto s9 = stepStartState(a.model, a.roles, a.ref, e);
    const StanceRoles& r = a.roles.roles(stride::common::Side::kLeft);
    EXPECT_NEAR(s9.q[r.q2] - t0.q[r.q2], 0.01, 1e-12);
    EXPECT_NEAR(s9.qd[r.q2] - t0.qd[r.q2], 0.01, 1e-12);
    EXPECT_NEAR(r.theta_coeff.dot(s9.qd) - r.theta_coeff.dot(t0.qd), 0.01, 1e-12);
    // The swing (old stance) foot keeps its pose relative to the stance foot: flat on the ground.
    const auto before = a.model.linkPose(t0.q, r.swing_foot_link, r.stance_foot_link);
    const auto after = a.model.linkPose(s9.q, r.swing_foot_link, r.stance_foot_link);
    EXPECT_LT((before.translation() - after.translation()).norm(), 1e-9);
    EXPECT_LT((before.linear() - after.linear()).norm(), 1e-9);
    EXPECT_LT(swingCornerHeights(a.model, s9.q, r.swing_foot_link, r.stance_foot_link, a.sole)
                  .cwiseAbs()
                  .maxCoeff(),
              1e-6);
}

}  // namespace
}  // namespace stride::hzd
