// The classical baseline, eq. (38) of the steering paper, with the step-start modification.
#include <gtest/gtest.h>

#include "stride/hzd/computed_torque.hpp"
#include "test_helpers.hpp"

namespace stride::hzd {
namespace {

using test::fixtureModel;
using test::fixtureRoles;
using test::randomVector;

TEST(ComputedTorque, TracksTheTimeReferenceAndStartsOnTheModifiedOne) {
    const auto& m = fixtureModel();
    const auto& roles = fixtureRoles();
    const ReferenceGait ref = test::syntheticReference();
    const ComputedTorqueParams p;
    ComputedTorqueController ctl(m, roles, ref, p);
    const Eigen::Vector3d g(0, 0, -model::kStandardGravity_m_s2);
    std::mt19937 rng(13);
    for (stride::common::Side st : {stride::common::Side::kLeft, stride::common::Side::kRight}) {
        const StanceRoles& r = roles.roles(st);
        TimeSample ts;
        ref.atPhase(0.0, ts);
        const Eigen::MatrixXd& E = roles.legExchange();
        const Eigen::VectorXd qd_ref =
            st == stride::common::Side::kRight ? Eigen::VectorXd(E * ts.qd) : ts.qd;
        const Eigen::VectorXd q_ref =
            st == stride::common::Side::kRight ? Eigen::VectorXd(E * ts.q) : ts.q;
        // Step start with an error: the modified reference starts at the state, so (38) asks for
        // the reference acceleration plus the modification's curvature, not a PD kick.
        ComputedTorqueController::Input in;
        in.q = q_ref + randomVector(rng, 14, 0.01);
        in.qd = qd_ref + randomVector(rng, 14, 0.01);
        in.stance = st;
        in.step_started = true;
        const ComputedTorqueController::Output& out = ctl.step(in);
        ASSERT_TRUE(out.ok);
        EXPECT_NEAR((out.q_desired - in.q).norm(), 0.0, 1e-12);
        const Eigen::VectorXd tau =
            m.inverseDynamics(r.stance_foot_link, in.q, in.qd, out.qdd, g);  // eq. (1)
        EXPECT_NEAR((tau - out.tau).norm(), 0.0, 1e-9);
        // On the reference and past mid-step (no modification): q̈ = q̈^d exactly.
        ref.atPhase(0.7, ts);
        in.q = st == stride::common::Side::kRight ? Eigen::VectorXd(E * ts.q) : ts.q;
        in.qd = st == stride::common::Side::kRight ? Eigen::VectorXd(E * ts.qd) : ts.qd;
        in.time_in_step_s = 0.7 * ref.duration();
        in.step_started = false;
        const ComputedTorqueController::Output& on = ctl.step(in);
        const Eigen::VectorXd qdd_d =
            st == stride::common::Side::kRight ? Eigen::VectorXd(E * ts.qdd) : ts.qdd;
        EXPECT_NEAR((on.qdd - qdd_d).norm(), 0.0, 1e-9);
        // An error past mid-step is fought by the PD of eq. (38).
        in.q[r.q2] += 0.01;
        const ComputedTorqueController::Output& pd = ctl.step(in);
        EXPECT_NEAR(pd.qdd[r.q2] - qdd_d[r.q2], -p.kp_1_s2 * 0.01, 1e-9);
    }
}

}  // namespace
}  // namespace stride::hzd
