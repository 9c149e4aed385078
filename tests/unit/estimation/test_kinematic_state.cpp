// Kinematic state (CoM, DCM, support foot, contacts) on the kid-size URDF.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kid_model.hpp"
#include "stride/estimation/kinematic_state.hpp"
#include "stride/math/fused_angles.hpp"
#include "stride/math/rotations.hpp"
#include "stride/model/robot_model.hpp"

namespace se = stride::estimation;
namespace sm = stride::model;
namespace st = stride::testing;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::VectorXd;

namespace {

using st::haltPose;
using st::idx;
using st::kid;

Vector3d sole(const VectorXd& q, const char* link) {
    return kid().linkPose(q, kid().linkIndex(link)) * Vector3d(0, 0, -0.039);
}

// Rz(y) Ry(p) Rx(r) (libs/math ZYX Euler angles).
Quaterniond rpy(double r, double p, double y) {
    return stride::math::quatFromEuler({y, p, r});
}

}  // namespace

TEST(KinematicState, UprightMatchesForwardKinematics) {
    const VectorXd q = haltPose();
    se::KinematicState ks(kid(), {}, q);
    const auto& o = ks.update(0.0, q, Quaterniond::Identity());
    ASSERT_TRUE(o.valid);
    const Vector3d com = kid().centerOfMass(q);
    const Vector3d sl = sole(q, "left_foot"), sr = sole(q, "right_foot");
    // Symmetric pose: both soles at the same height, both in contact, left chosen on a tie.
    EXPECT_NEAR(sl.z(), sr.z(), 1e-12);
    EXPECT_TRUE(o.contact_left);
    EXPECT_TRUE(o.contact_right);
    const Vector3d s = o.support_foot == stride::common::Side::kLeft ? sl : sr;
    EXPECT_LT((o.com_pos_m - (com - s)).norm(), 1e-12);
    EXPECT_NEAR(ks.comHeight(), com.z() - sl.z(), 1e-12);
    EXPECT_NEAR(o.omega0_rad_s, std::sqrt(9.80665 / ks.comHeight()), 1e-12);
    EXPECT_GT(ks.comHeight(), 0.3);
    EXPECT_NEAR(o.trunk_height_m, -s.z(), 1e-12);
    EXPECT_LT(o.com_vel_m_s.norm(), 1e-12);
    EXPECT_LT((o.dcm_m.head<2>() - o.com_pos_m.head<2>()).norm(), 1e-12);
}

TEST(KinematicState, TiltRotatesTheVectorAndYawDoesNot) {
    const VectorXd q = haltPose();
    const Vector3d d = kid().centerOfMass(q) - sole(q, "left_foot");
    for (double pitch : {-0.4, -0.1, 0.2, 0.4}) {
        for (double roll : {-0.3, 0.0, 0.25}) {
            se::KinematicState a(kid(), {}, q), b(kid(), {}, q);
            const auto& oa = a.update(0.0, q, rpy(roll, pitch, 0.0));
            const auto& ob = b.update(0.0, q, rpy(roll, pitch, 1.3));
            // Same tilt, different heading: identical in the tilt frame.
            EXPECT_LT((oa.com_pos_m - ob.com_pos_m).norm(), 1e-12);
            // The tilt frame differs from the world frame by a rotation about the vertical only:
            // same heights and horizontal lengths as the world-frame vector. Check the left-sole
            // vector (the support foot may be either, the lower one).
            const Vector3d dw = rpy(roll, pitch, 0.0) * d;
            const double psi = stride::math::fusedFromQuat(rpy(roll, pitch, 0.0)).fused_yaw;
            const Vector3d dl = Eigen::AngleAxisd(-psi, Vector3d::UnitZ()) * dw;
            EXPECT_NEAR(dl.z(), dw.z(), 1e-15);
            const Vector3d got = oa.support_foot == stride::common::Side::kLeft
                                     ? oa.com_pos_m
                                     : Vector3d(oa.com_pos_m + oa.sole_right_m - oa.sole_left_m);
            EXPECT_LT((got - dl).norm(), 1e-12) << pitch << " " << roll;
            // The support foot is the lower sole.
            const double zl = oa.sole_left_m.z(), zr = oa.sole_right_m.z();
            if (std::abs(zl - zr) > 1e-9) {
                EXPECT_EQ(oa.support_foot,
                          zl < zr ? stride::common::Side::kLeft : stride::common::Side::kRight);
            }
        }
    }
    // The fused yaw removed is the trunk's: R_tilt has zero fused yaw.
    const Eigen::Matrix3d R = se::KinematicState::tiltRotation(rpy(0.2, 0.3, 2.0));
    EXPECT_NEAR(stride::math::fusedFromRotmat(R).fused_yaw, 0.0, 1e-12);
}

TEST(KinematicState, SupportSwitchHasHysteresisAndNoVelocityJump) {
    VectorXd q = haltPose();
    se::KinematicStateParams p;
    p.velocity_time_constant_s = 0.0;
    se::KinematicState ks(kid(), p, q);
    const double dt = 0.002;
    // Lift the right foot (more knee and hip flexion): left support.
    auto lift = [&](const std::string& side, double a) {
        VectorXd r = haltPose();
        r[idx(side + "_hip_pitch")] = -0.25 - a;
        r[idx(side + "_knee_pitch")] = 0.5 + 2 * a;
        r[idx(side + "_ankle_pitch")] = -0.25 - a;
        return r;
    };
    ks.update(0.0, lift("right", 0.2), Quaterniond::Identity());
    EXPECT_EQ(ks.output().support_foot, stride::common::Side::kLeft);
    EXPECT_FALSE(ks.output().contact_right);
    // Right foot lowered again: a tie and small differences keep the left support.
    ks.update(dt, lift("right", 0.0), Quaterniond::Identity());
    EXPECT_EQ(ks.output().support_foot, stride::common::Side::kLeft);
    ks.update(dt, lift("left", 0.02), Quaterniond::Identity());  // left < 5 mm higher
    const double dz = ks.output().sole_left_m.z() - ks.output().sole_right_m.z();
    ASSERT_GT(dz, 0.0);
    ASSERT_LT(dz, 0.005);
    EXPECT_EQ(ks.output().support_foot, stride::common::Side::kLeft);
    // A standing still robot whose support switches: no velocity spike.
    const VectorXd up = lift("left", 0.2);
    ks.update(dt, up, Quaterniond::Identity());
    EXPECT_EQ(ks.output().support_foot, stride::common::Side::kRight);
    ks.update(dt, up, Quaterniond::Identity());
    EXPECT_LT(ks.output().com_vel_m_s.norm(), 1e-9);
}

TEST(KinematicState, VelocityMatchesComJacobianAndDcm) {
    const VectorXd q0 = haltPose();
    se::KinematicStateParams p;
    p.velocity_time_constant_s = 0.0;
    se::KinematicState ks(kid(), p, q0);
    // Both legs sway in roll together (hip roll +a, ankle roll -a): the CoM moves sideways.
    const double dt = 0.001, rate = 0.3;
    VectorXd qd = VectorXd::Zero(kid().numDofs());
    for (const char* side : {"left", "right"}) {
        qd[idx(std::string(side) + "_hip_roll")] = rate;
        qd[idx(std::string(side) + "_ankle_roll")] = -rate;
    }
    VectorXd q = q0;
    for (int k = 0; k < 100; ++k) {
        ks.update(k == 0 ? 0.0 : dt, q, Quaterniond::Identity());
        q += qd * dt;
    }
    q -= qd * dt;
    // Central estimate: the finite difference is the velocity half a step back.
    const VectorXd qm = q - 0.5 * dt * qd;
    const int s = ks.output().support_foot == stride::common::Side::kLeft
                      ? kid().linkIndex("left_foot")
                      : kid().linkIndex("right_foot");
    const Vector3d v_com = kid().comJacobian(qm) * qd;
    const Vector3d v_sole =
        kid().frameJacobian(qm, s, -1, Vector3d(0, 0, -0.039)).topRows<3>() * qd;
    const Vector3d v = v_com - v_sole;
    EXPECT_LT((ks.output().com_vel_m_s - v).norm(), 1e-6)
        << ks.output().com_vel_m_s.transpose() << " vs " << v.transpose();
    EXPECT_GT(v.norm(), 0.05);
    const auto& o = ks.output();
    EXPECT_LT(
        (o.dcm_m.head<2>() - (o.com_pos_m.head<2>() + o.com_vel_m_s.head<2>() / o.omega0_rad_s))
            .norm(),
        1e-15);
    // A gap restarts the velocity.
    ks.update(1.0, q, Quaterniond::Identity());
    EXPECT_EQ(ks.output().com_vel_m_s.norm(), 0.0);
}

TEST(KinematicState, RejectsBadInput) {
    se::KinematicStateParams p;
    p.support_hysteresis_m = -1;
    EXPECT_THROW(se::KinematicState(kid(), p, haltPose()), std::invalid_argument);
    EXPECT_THROW(se::KinematicState(kid(), {}, VectorXd::Zero(3)), std::invalid_argument);
    EXPECT_THROW(se::KinematicState(kid(), {}, haltPose(), "no_such_foot"), std::out_of_range);
    se::KinematicState ks(kid(), {}, haltPose());
    EXPECT_THROW(ks.update(0.0, VectorXd::Zero(3), Quaterniond::Identity()), std::invalid_argument);
}
