// The proposed law (§4, eq. 30–31 then eq. 1) on the fixture: the q̈ it solves for puts the ZMP of
// the full model at ZMP^d(θ), the step-start modification cancels the initial output errors, and
// bad input gives no torques.
#include <gtest/gtest.h>

#include "stride/hzd/zmp_controller.hpp"
#include "test_helpers.hpp"

namespace stride::hzd {
namespace {

using test::fixtureModel;
using test::fixtureRoles;
using test::randomVector;

TEST(ZmpController, ZmpIsPlacedAtTheReferenceAndOutputsStartOnTheModifiedReference) {
    const auto& m = fixtureModel();
    const auto& roles = fixtureRoles();
    const ReferenceGait ref = test::syntheticReference();
    ZmpController ctl(m, roles, ref, test::kFixtureSoleHeight_m, ZmpControllerParams{});
    std::mt19937 rng(12);
    for (stride::common::Side st : {stride::common::Side::kLeft, stride::common::Side::kRight}) {
        ReferenceSample s;
        ref.atTheta(-0.1, st, roles.legExchange(), s);
        ZmpController::Input in;
        in.q = s.h + randomVector(rng, 14, 0.01);
        in.qd = s.dh * 0.8 + randomVector(rng, 14, 0.01);
        in.stance = st;
        in.step_started = true;
        const ZmpController::Output& out = ctl.step(in);
        ASSERT_EQ(out.status, ZmpControlStatus::kOk);
        EXPECT_NEAR((out.zmp - out.zmp_desired).norm(), 0.0, 1e-9);  // eq. (10)
        EXPECT_NEAR(out.y3.norm(), 0.0, 1e-12);  // y_3c = 0 just after the step start (eq. 27)
        // ... and so does the swing ankle's: ξ_xyc(θ_i) = ξ_xy (y_2c = 0, eq. 25).
        Eigen::VectorXd xc, xc1, xc2;
        ctl.ankleModification().evaluate(out.theta, xc, xc1, xc2);
        EXPECT_NEAR((xc - out.xi.head<2>()).norm(), 0.0, 1e-12);
        EXPECT_GT(out.xi.head<2>().norm(), 1e-5);  // there was an error to cancel
        // Torques: Γ from inverse dynamics with the solved q̈ reproduce that q̈ through the
        // stance-rooted forward dynamics M q̈ = Γ − b.
        const Eigen::Vector3d g(0, 0, -model::kStandardGravity_m_s2);
        const int stance_link = roles.roles(st).stance_foot_link;
        const Eigen::VectorXd b =
            m.inverseDynamics(stance_link, in.q, in.qd, Eigen::VectorXd::Zero(14), g);
        const Eigen::VectorXd qdd = m.massMatrix(stance_link, in.q).ldlt().solve(out.tau - b);
        EXPECT_NEAR((qdd - out.qdd).norm(), 0.0, 1e-6 * (1.0 + qdd.norm()));
        // Later in the step (no new start) the errors are no longer cancelled but the ZMP is.
        in.step_started = false;
        in.q += randomVector(rng, 14, 0.01);
        const ZmpController::Output& later = ctl.step(in);
        ASSERT_EQ(later.status, ZmpControlStatus::kOk);
        EXPECT_NEAR((later.zmp - later.zmp_desired).norm(), 0.0, 1e-9);
        EXPECT_GT(later.y3.norm(), 1e-4);
    }
}

TEST(ZmpController, InvalidInputGivesNoTorques) {
    const auto& m = fixtureModel();
    const ReferenceGait ref = test::syntheticReference();
    ZmpController ctl(m, fixtureRoles(), ref, test::kFixtureSoleHeight_m, ZmpControllerParams{});
    ZmpController::Input in;
    in.q = Eigen::VectorXd::Zero(13);
    in.qd = Eigen::VectorXd::Zero(14);
    EXPECT_EQ(ctl.step(in).status, ZmpControlStatus::kInvalidInput);
    in.q = Eigen::VectorXd::Zero(14);
    in.q[3] = std::numeric_limits<double>::quiet_NaN();
    const ZmpController::Output& out = ctl.step(in);
    EXPECT_EQ(out.status, ZmpControlStatus::kInvalidInput);
    EXPECT_EQ(out.tau.norm(), 0.0);
}

}  // namespace
}  // namespace stride::hzd
