#include "stride/gait/pose_spaces.hpp"
#include "stride/model/kid_robot.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <random>

namespace stride::gait {
namespace {

using model::LegKinematics;
using model::RobotModel;
using model::Vector6d;

std::string testBiped() {
    return std::string(STRIDE_SOURCE_DIR) + "/tests/unit/model/data/test_biped.urdf";
}
std::string kidUrdf() {
    return std::string(STRIDE_SOURCE_DIR) + "/config/robots/kid/robot.urdf";
}

LegKinematics leg(const RobotModel& m, const std::string& side) {
    return LegKinematics::fromModel(m, model::LegJointNames::withPrefix(side + "_"),
                                    model::LegKinematicsParams{.foot_link = side + "_foot"});
}

double uniform(std::mt19937& rng, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

JointLegPose randomJointLeg(std::mt19937& rng, double knee_lo = -0.3, double knee_hi = 2.6) {
    return JointLegPose{uniform(rng, -0.8, 0.8), uniform(rng, -0.5, 0.5),
                        uniform(rng, -1.5, 0.8), uniform(rng, knee_lo, knee_hi),
                        uniform(rng, -1.0, 1.0), uniform(rng, -0.5, 0.5)};
}

void expectNear(const JointLegPose& a, const JointLegPose& b, double tol) {
    EXPECT_LE((a.toVector() - b.toVector()).cwiseAbs().maxCoeff(), tol)
        << a.toVector().transpose() << "\n"
        << b.toVector().transpose();
}

void expectNear(const AbstractLegPose& a, const AbstractLegPose& b, double tol) {
    EXPECT_NEAR(a.extension, b.extension, tol);
    EXPECT_NEAR(a.angle_x, b.angle_x, tol);
    EXPECT_NEAR(a.angle_y, b.angle_y, tol);
    EXPECT_NEAR(a.angle_z, b.angle_z, tol);
    EXPECT_NEAR(a.foot_angle_x, b.foot_angle_x, tol);
    EXPECT_NEAR(a.foot_angle_y, b.foot_angle_y, tol);
}

void expectNear(const InverseLegPose& a, const InverseLegPose& b, double tol) {
    EXPECT_LT((a.foot_pos - b.foot_pos).norm(), tol);
    EXPECT_LT(a.foot_rot.angularDistance(b.foot_rot), tol);
}

TEST(PoseSpaces, AbstractFromJointFollowsEquations4To6) {
    const JointLegPose j{0.1, 0.2, -0.5, 1.0, -0.3, 0.05};
    const AbstractLegPose a = toAbstract(j);
    EXPECT_NEAR(a.extension, 1.0 - std::cos(0.5), 1e-15);  // eq. (4)
    EXPECT_DOUBLE_EQ(a.angle_z, 0.1);                      // eq. (4)
    EXPECT_NEAR(a.angle_y, -0.5 + 0.5, 1e-15);             // eq. (5)
    EXPECT_DOUBLE_EQ(a.angle_x, 0.2);                      // eq. (5)
    EXPECT_NEAR(a.foot_angle_y, 0.0 - 0.3 + 0.5, 1e-15);   // eq. (6)
    EXPECT_NEAR(a.foot_angle_x, 0.2 + 0.05, 1e-15);        // eq. (6)
    // Straight and fully folded legs.
    EXPECT_EQ(toAbstract(JointLegPose{}).extension, 0.0);
    EXPECT_NEAR(toAbstract(JointLegPose{.knee_pitch = std::numbers::pi}).extension, 1.0, 1e-15);
    // Arms: elbow bent by -1 rad gives extension 1 - cos(0.5) and a centre line half way.
    const AbstractArmPose arm = toAbstract(JointArmPose{0.4, 0.1, -1.0});
    EXPECT_NEAR(arm.extension, 1.0 - std::cos(0.5), 1e-15);
    EXPECT_NEAR(arm.angle_y, -0.1, 1e-15);
    EXPECT_DOUBLE_EQ(arm.angle_x, 0.1);
}

TEST(PoseSpaces, JointAbstractRoundTripsAreExact) {
    std::mt19937 rng(1);
    for (int trial = 0; trial < 1000; ++trial) {
        JointLegPose j = randomJointLeg(rng, -std::numbers::pi, std::numbers::pi);
        if (trial == 0) j = JointLegPose{};
        if (trial == 1) j.knee_pitch = 1e-9;  // nearly straight: stable extension formula
        if (trial == 2) j.knee_pitch = -1e-12;
        if (trial == 3) j.knee_pitch = std::numbers::pi;  // fully folded
        expectNear(toJoint(toAbstract(j)), j, 1e-12);
        if (trial == 1) {
            EXPECT_NEAR(toJoint(toAbstract(j)).knee_pitch, 1e-9, 1e-24);
        }
        const JointArmPose arm{uniform(rng, -3, 3), uniform(rng, -0.5, 2.5),
                               uniform(rng, -std::numbers::pi, std::numbers::pi)};
        const JointArmPose arm2 = toJoint(toAbstract(arm));
        EXPECT_NEAR(arm2.shoulder_pitch, arm.shoulder_pitch, 1e-12);
        EXPECT_NEAR(arm2.shoulder_roll, arm.shoulder_roll, 1e-12);
        EXPECT_NEAR(arm2.elbow_pitch, arm.elbow_pitch, 1e-12);

        const AbstractLegPose a{uniform(rng, -1, 1),     uniform(rng, -0.5, 0.5),
                                uniform(rng, -1, 1),     uniform(rng, -0.8, 0.8),
                                uniform(rng, -0.5, 0.5), uniform(rng, -1, 1)};
        expectNear(toAbstract(toJoint(a)), a, 1e-12);
    }
    // Extension beyond the folded limit is coerced to knee = pi.
    EXPECT_NEAR(toJoint(AbstractLegPose{.extension = 1.5}).knee_pitch, std::numbers::pi, 1e-15);
    EXPECT_NEAR(toJoint(AbstractLegPose{.extension = -3.0}).knee_pitch, -std::numbers::pi, 1e-15);
    EXPECT_EQ(toJoint(AbstractLegPose{}).knee_pitch, 0.0);
    // Arm extension bends the elbow negatively (kid URDF elbow limits [-2.4, 0.05]).
    EXPECT_LT(toJoint(AbstractArmPose{.extension = 0.3}).elbow_pitch, 0.0);
}

TEST(PoseSpaces, WholeBodyVectorsUseTheProjectJointOrder) {
    Eigen::VectorXd q(18);
    for (int i = 0; i < 18; ++i) q[i] = 0.01 * (i + 1);
    const JointPose p = JointPose::fromVector(q);
    EXPECT_DOUBLE_EQ(p.left_leg.hip_yaw, 0.01);
    EXPECT_DOUBLE_EQ(p.right_leg.ankle_roll, 0.12);
    EXPECT_DOUBLE_EQ(p.left_arm.shoulder_pitch, 0.13);
    EXPECT_DOUBLE_EQ(p.right_arm.elbow_pitch, 0.18);
    EXPECT_EQ(p.toVector(), q);
    const JointPose back = toJoint(toAbstract(p));
    EXPECT_LT((back.toVector() - q).norm(), 1e-14);
    EXPECT_THROW(JointPose::fromVector(Eigen::VectorXd::Zero(12)), std::invalid_argument);
    // The order is the one of kidJointOrder().
    const auto names = model::kidJointOrder();
    EXPECT_EQ(names[5], "left_ankle_roll");
    EXPECT_EQ(names[14], "left_elbow_pitch");
}

TEST(PoseSpaces, MirroringIsAnInvolutionAndCommutesWithConversions) {
    std::mt19937 rng(2);
    const RobotModel m = RobotModel::fromUrdfFile(testBiped(), model::kidJointOrder());
    const LegKinematics left = leg(m, "left");
    const LegKinematics right = leg(m, "right");
    for (int trial = 0; trial < 100; ++trial) {
        const JointLegPose j = randomJointLeg(rng);
        expectNear(mirrored(mirrored(j)), j, 0.0);
        expectNear(toAbstract(mirrored(j)), mirrored(toAbstract(j)), 1e-15);
        // The right leg in the mirrored pose is the mirror image of the left leg.
        expectNear(toInverse(mirrored(j), right), mirrored(toInverse(j, left)), 1e-12);
        const InverseLegPose inv = toInverse(j, left);
        expectNear(mirrored(mirrored(inv)), inv, 1e-15);
    }
    JointPose p;
    p.left_leg = randomJointLeg(rng);
    p.right_arm = JointArmPose{0.3, -0.2, -0.7};
    const JointPose mp = mirrored(p);
    EXPECT_DOUBLE_EQ(mp.right_leg.hip_roll, -p.left_leg.hip_roll);
    EXPECT_DOUBLE_EQ(mp.left_arm.shoulder_roll, 0.2);
    EXPECT_LT((mirrored(mp).toVector() - p.toVector()).norm(), 1e-15);
    const AbstractPose ap = toAbstract(p);
    EXPECT_LT((toJoint(mirrored(ap)).toVector() - mp.toVector()).norm(), 1e-14);
}

void expectInverseRoundTrips(const RobotModel& m, unsigned seed) {
    std::mt19937 rng(seed);
    for (const std::string side : {"left", "right"}) {
        const LegKinematics k = leg(m, side);
        const double straight = k.straightKneeAngle();
        for (int trial = 0; trial < 300; ++trial) {
            // Walking-like range, knee on the IK branch (bent beyond the collinear pose).
            JointLegPose j = randomJointLeg(rng, straight + 0.01, 2.3);
            if (side == "right") j = mirrored(j);
            model::LegIkResult ik;
            expectNear(toJoint(toInverse(j, k), k, &ik), j, 1e-9);
            EXPECT_TRUE(ik.reachable);
            const AbstractLegPose a = toAbstract(j);
            expectNear(toAbstract(toInverse(a, k), k), a, 1e-9);
            const InverseLegPose inv = toInverse(j, k);
            expectNear(toInverse(toJoint(inv, k), k), inv, 1e-12);
        }
    }
}

TEST(PoseSpaces, InverseJointAndAbstractRoundTripsOnTheTestBiped) {
    expectInverseRoundTrips(RobotModel::fromUrdfFile(testBiped(), model::kidJointOrder()), 3);
}

TEST(PoseSpaces, InverseSpaceEdgeCases) {
    const RobotModel m = RobotModel::fromUrdfFile(testBiped(), model::kidJointOrder());
    const LegKinematics k = leg(m, "left");
    // Straight leg (collinear, the reach singularity): the pose still round trips exactly, the
    // angles to the precision acos allows there.
    JointLegPose straight;
    straight.knee_pitch = k.straightKneeAngle();
    model::LegIkResult ik;
    const InverseLegPose inv = toInverse(straight, k);
    expectNear(toInverse(toJoint(inv, k, &ik), k), inv, 1e-12);
    EXPECT_TRUE(ik.reachable);
    expectNear(toJoint(inv, k), straight, 1e-7);
    // Foot beyond reach: clamped, reported, orientation kept.
    InverseLegPose far = inv;
    far.foot_pos.z() -= 0.05;
    const JointLegPose j = toJoint(far, k, &ik);
    EXPECT_FALSE(ik.reachable);
    EXPECT_NEAR(ik.reach_error_m, 0.05, 1e-3);
    EXPECT_LT(toInverse(j, k).foot_rot.angularDistance(far.foot_rot), 1e-12);
    // Zero foot angles keep the sole parallel to the trunk whatever the leg angles (angle_z = 0).
    const AbstractLegPose flat{.extension = 0.2, .angle_x = 0.3, .angle_y = -0.4};
    EXPECT_LT(toInverse(flat, k).foot_rot.angularDistance(Eigen::Quaterniond::Identity()), 1e-15);
    // Joint-limit violations are reported but not clamped.
    const AbstractLegPose folded{.extension = 0.95};
    toAbstract(toInverse(folded, k), k, &ik);
    EXPECT_FALSE(ik.within_limits);  // knee 2.69 rad > 2.6 rad limit of the test biped
    EXPECT_NEAR(toInverse(toJoint(folded), k).footPosFromHip(k).norm(),
                (k.anklePoint(toJoint(folded).toVector()) - k.geometry().hip_point_m +
                 Eigen::Vector3d(0, 0, -0.039))
                    .norm(),
                1e-12);
}

TEST(PoseSpaces, KidRobotLegExtensionIsTheLegLength) {
    ASSERT_TRUE(std::filesystem::exists(kidUrdf())) << kidUrdf() << ": the committed robot";
    const RobotModel m = RobotModel::fromUrdfFile(kidUrdf(), model::kidJointOrder());
    expectInverseRoundTrips(m, 4);
    // Equal, straight thigh and shank (0.2 m): the hip-ankle distance is 2 L (1 - eta) and the
    // hip-ankle line points along Rz(xi_Lz) Rx(xi_Lx) Ry(xi_Ly) (0, 0, -1).
    const LegKinematics k = leg(m, "left");
    ASSERT_NEAR(k.straightKneeAngle(), 0.0, 1e-12);
    std::mt19937 rng(5);
    for (int trial = 0; trial < 100; ++trial) {
        const AbstractLegPose a{uniform(rng, 0, 0.9),    uniform(rng, -0.4, 0.4),
                                uniform(rng, -1, 1),     uniform(rng, -0.8, 0.8),
                                uniform(rng, -0.3, 0.3), uniform(rng, -0.5, 0.5)};
        const Eigen::Vector3d hip_to_ankle =
            k.anklePoint(toJoint(a).toVector()) - k.geometry().hip_point_m;
        EXPECT_NEAR(hip_to_ankle.norm(), 0.4 * (1.0 - a.extension), 1e-12);
        const Eigen::Vector3d dir = Eigen::AngleAxisd(a.angle_z, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(a.angle_x, Eigen::Vector3d::UnitX()) *
                                    Eigen::AngleAxisd(a.angle_y, Eigen::Vector3d::UnitY()) *
                                    Eigen::Vector3d(0, 0, -1);
        EXPECT_LT((hip_to_ankle.normalized() - dir).norm(), 1e-12);
    }
}

}  // namespace
}  // namespace stride::gait
