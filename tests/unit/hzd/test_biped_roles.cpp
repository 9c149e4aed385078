// The paper's joint roles (§2.1, §4.3, eq. 8, 18–20) and the leg exchange E of eq. (7).
#include <gtest/gtest.h>

#include "test_helpers.hpp"

namespace stride::hzd {
namespace {

using test::fixtureModel;
using test::fixtureRoles;

TEST(BipedRoles, ChainAndRolesFollowThePaper) {
    const auto& m = fixtureModel();
    const StanceRoles& r = fixtureRoles().roles(stride::common::Side::kLeft);
    // q1..q14 from the left (stance) foot up to the torso and down to the right foot.
    const char* expected[14] = {"left_ankle_yaw",   "left_ankle_roll",  "left_ankle_pitch",
                                "left_knee_pitch",  "left_hip_pitch",   "left_hip_roll",
                                "left_hip_yaw",     "right_hip_yaw",    "right_hip_roll",
                                "right_hip_pitch",  "right_knee_pitch", "right_ankle_pitch",
                                "right_ankle_roll", "right_ankle_yaw"};
    for (int k = 0; k < 14; ++k)
        EXPECT_EQ(r.chain[static_cast<size_t>(k)], m.jointIndex(expected[k]));
    EXPECT_EQ(r.q2, m.jointIndex("left_ankle_roll"));
    for (int idx : r.Q) {
        EXPECT_NE(idx, r.q2);
        EXPECT_NE(idx, r.stance_ankle_pitch);
        EXPECT_NE(idx, r.swing_ankle_pitch);
        EXPECT_NE(idx, r.swing_ankle_roll);
    }
    EXPECT_EQ(r.Q[0], m.jointIndex("left_ankle_yaw"));
    EXPECT_EQ(r.Q[9], m.jointIndex("right_ankle_yaw"));
}

// θ is the sagittal angle of the line from the stance ankle to the hip (Fig. 3): check against
// the geometry for bent knees.
TEST(BipedRoles, ThetaIsTheVirtualLegAngle) {
    const auto& m = fixtureModel();
    const auto& roles = fixtureRoles();
    for (stride::common::Side s : {stride::common::Side::kLeft, stride::common::Side::kRight}) {
        const StanceRoles& r = roles.roles(s);
        Eigen::VectorXd q = Eigen::VectorXd::Zero(14);
        q[r.stance_ankle_pitch] = 0.2;
        q[r.stance_knee] = 0.5;
        q[r.chain[4]] = -0.7;  // stance hip pitch: any value, θ does not depend on it
        const int hip = m.link(m.dofJoint(r.chain[4]).child_link).parent_joint;
        const Eigen::Vector3d hip_pos =
            m.linkPose(q, m.joints()[static_cast<size_t>(hip)].child_link, r.stance_foot_link)
                .translation();
        const double geometric = std::atan2(hip_pos.x(), hip_pos.z());
        EXPECT_NEAR(roles.theta(s, q), geometric, 1e-12);
    }
}

TEST(BipedRoles, LegExchangeMirrorsTheRobot) {
    const auto& m = fixtureModel();
    const auto& roles = fixtureRoles();
    const Eigen::MatrixXd& E = roles.legExchange();
    EXPECT_NEAR((E * E - Eigen::MatrixXd::Identity(14, 14)).norm(), 0.0, 1e-12);
    std::mt19937 rng(5);
    const Eigen::VectorXd q = test::randomVector(rng, 14, 0.5);
    const Eigen::VectorXd qm = E * q;
    const int lf = m.linkIndex("left_foot"), rf = m.linkIndex("right_foot");
    // The swing foot seen from the stance foot, mirrored in the sagittal plane.
    const Eigen::Isometry3d a = m.linkPose(q, rf, lf);
    const Eigen::Isometry3d b = m.linkPose(qm, lf, rf);
    const Eigen::Matrix3d S = Eigen::Vector3d(1, -1, 1).asDiagonal();
    EXPECT_NEAR((S * a.translation() - b.translation()).norm(), 0.0, 1e-12);
    EXPECT_NEAR((S * a.linear() * S - b.linear()).norm(), 0.0, 1e-12);
    // θ of the mirrored configuration with the other stance leg is the same.
    EXPECT_NEAR(roles.theta(stride::common::Side::kLeft, q),
                roles.theta(stride::common::Side::kRight, qm), 1e-12);
}

}  // namespace
}  // namespace stride::hzd
