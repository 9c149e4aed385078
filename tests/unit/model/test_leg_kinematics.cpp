#include "stride/model/kid_robot.hpp"
#include "stride/model/leg_kinematics.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace stride::model {
namespace {

using testing::dataPath;

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string replaceOnce(std::string s, const std::string& from, const std::string& to) {
    const size_t pos = s.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    if (pos != std::string::npos) s.replace(pos, from.size(), to);
    return s;
}

LegKinematics leg(const RobotModel& m, const std::string& side) {
    return LegKinematics::fromModel(m, LegJointNames::withPrefix(side + "_"),
                                    LegKinematicsParams{.foot_link = side + "_foot"});
}

// Random angles in the limits, on the IK's knee branch (bent beyond the collinear pose).
Vector6d randomLegAngles(std::mt19937& rng, const LegKinematics& k) {
    const LegGeometry& g = k.geometry();
    Vector6d q;
    for (int i = 0; i < 6; ++i) {
        double lo = std::max(g.lower_rad[i], -1.5);
        double hi = std::min(g.upper_rad[i], 1.5);
        if (i == kKneePitch) {
            // knee angle about the canonical +y axis >= the collinear angle
            const double straight = k.straightKneeAngle();
            if (g.axis_sign[kKneePitch] > 0)
                lo = std::max(lo, straight);
            else
                hi = std::min(hi, -straight);
        }
        std::uniform_real_distribution<double> u(lo + 0.02 * (hi - lo), hi - 0.02 * (hi - lo));
        q[i] = u(rng);
    }
    return q;
}

void expectRoundTrips(const RobotModel& m, const LegKinematics& k, int seed) {
    std::mt19937 rng(static_cast<unsigned>(seed));
    const int foot = m.findLink(
        k.geometry().q_index[0] == m.jointIndex("left_hip_yaw") ? "left_foot" : "right_foot");
    for (int trial = 0; trial < 200; ++trial) {
        Vector6d q = randomLegAngles(rng, k);
        const double straight_q = k.geometry().axis_sign[kKneePitch] * k.straightKneeAngle();
        if (trial == 0) q.setZero();                                       // zero pose
        if (trial == 1) q = Vector6d::Zero(), q[kKneePitch] = straight_q;  // collinear, max reach
        // With offset links the zero pose lies on the other knee branch: only the pose round trips.
        const bool other_branch = trial == 0 && std::abs(straight_q) > 1e-12;
        const Eigen::Isometry3d T = k.forward(q);
        // The closed form agrees with the full model (sole 0.039 m below the ankle).
        Eigen::VectorXd qf = Eigen::VectorXd::Zero(m.numDofs());
        k.insert(q, qf);
        const Eigen::Isometry3d Tm = m.linkPose(qf, foot, m.linkIndex("trunk"));
        EXPECT_LT((Tm * Eigen::Vector3d(0, 0, -0.039) - T.translation()).norm(), 1e-12);
        EXPECT_LT((Tm.linear() - T.linear()).norm(), 1e-12);
        const LegIkResult r = k.inverse(T);
        EXPECT_TRUE(r.reachable);
        if (!other_branch) {
            EXPECT_TRUE(r.within_limits) << q.transpose();
            // The collinear pose is the reach singularity: acos(1 - eps) loses half the digits.
            EXPECT_LT((r.q - q).norm(), trial == 1 ? 1e-7 : 1e-9)
                << "trial " << trial << "\n q  " << q.transpose() << "\n ik " << r.q.transpose();
        }
        EXPECT_TRUE(k.forward(r.q).isApprox(T, 1e-12));
        EXPECT_EQ(k.extract(qf), q);
    }
}

TEST(LegKinematics, ExtractsTheTestBipedGeometry) {
    const RobotModel m = RobotModel::fromUrdfFile(dataPath("test_biped.urdf"), kidJointOrder());
    for (const std::string side : {"left", "right"}) {
        const double sy = side == "left" ? 1.0 : -1.0;
        const LegKinematics k = leg(m, side);
        const LegGeometry& g = k.geometry();
        EXPECT_TRUE(g.hip_point_m.isApprox(Eigen::Vector3d(-0.02025, sy * 0.055, -0.1238), 1e-12));
        EXPECT_TRUE(g.thigh_xz_m.isApprox(Eigen::Vector2d(0.0, -0.2), 1e-12));
        EXPECT_TRUE(g.shank_xz_m.isApprox(Eigen::Vector2d(0.0055, -0.2), 1e-12));
        EXPECT_TRUE(g.sole_from_ankle_m.isApprox(Eigen::Vector3d(0, 0, -0.039), 1e-12));
        EXPECT_TRUE(g.foot_rot0.isIdentity(1e-15));
        for (double s : g.axis_sign) EXPECT_EQ(s, 1.0);
        EXPECT_EQ(g.q_index[0], m.jointIndex(side + "_hip_yaw"));
        EXPECT_EQ(g.q_index[5], m.jointIndex(side + "_ankle_roll"));
        EXPECT_NEAR(g.upper_rad[kKneePitch], 2.6, 1e-15);
    }
}

TEST(LegKinematics, InverseOfForwardRoundTrips) {
    const RobotModel m = RobotModel::fromUrdfFile(dataPath("test_biped.urdf"), kidJointOrder());
    expectRoundTrips(m, leg(m, "left"), 1);
    expectRoundTrips(m, leg(m, "right"), 2);
}

TEST(LegKinematics, HandlesNegativeAxesRotatedFootAndOffsets) {
    // Right knee axis flipped (knee limits mirrored), a rotated foot frame, left sole offset.
    std::string urdf = readFile(dataPath("test_biped.urdf"));
    const std::string knee_block = "<joint name=\"right_knee_pitch\" type=\"revolute\">";
    size_t pos = urdf.find(knee_block);
    ASSERT_NE(pos, std::string::npos);
    pos = urdf.find("<axis xyz=\"0 1 0\"/>", pos);
    urdf.replace(pos, 19, "<axis xyz=\"0 -1 0\"/>");
    pos = urdf.find("lower=\"0.0\" upper=\"2.6\"", pos);
    urdf.replace(pos, 24, "lower=\"-2.6\" upper=\"0.0\"");
    pos = urdf.find("<joint name=\"left_ankle_roll\"");
    pos = urdf.find("rpy=\"0 0 0\"", pos);
    urdf.replace(pos, 11, "rpy=\"0 0 0.3\"");  // foot frame yawed: ankle roll axis rotated too
    const RobotModel m = RobotModel::fromUrdfString(urdf, kidJointOrder());
    // The yawed left ankle roll joint frame makes its axis non-x: rejected with a clear message.
    try {
        leg(m, "left");
        ADD_FAILURE() << "expected an axis error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("joint 'left_ankle_roll' axis"), std::string::npos)
            << e.what();
    }
    const LegKinematics right = leg(m, "right");
    EXPECT_EQ(right.geometry().axis_sign[kKneePitch], -1.0);
    std::mt19937 rng(5);
    for (int trial = 0; trial < 100; ++trial) {
        const Vector6d q = randomLegAngles(rng, right);
        const LegIkResult r = right.inverse(right.forward(q));
        EXPECT_LT((r.q - q).norm(), 1e-9);
    }
}

TEST(LegKinematics, RotatedFootFrameAndSoleOffset) {
    // A foot link whose frame is rotated (fixed joint after the ankle roll) and a sole point that
    // is not straight below the ankle: still exact.
    std::string urdf = readFile(dataPath("test_biped.urdf"));
    urdf = replaceOnce(
        urdf, "</robot>",
        "  <link name=\"left_sole\"/>\n  <joint name=\"left_sole_fixed\" type=\"fixed\">\n"
        "    <parent link=\"left_foot\"/>\n    <child link=\"left_sole\"/>\n"
        "    <origin xyz=\"0.01 0.0 -0.02\" rpy=\"0.1 -0.2 0.4\"/>\n  </joint>\n</robot>");
    const RobotModel m = RobotModel::fromUrdfString(urdf, kidJointOrder());
    const LegKinematics k = LegKinematics::fromModel(
        m, LegJointNames::withPrefix("left_"),
        LegKinematicsParams{.foot_link = "left_sole",
                            .sole_in_foot_m = Eigen::Vector3d(0.02, -0.01, -0.019)});
    EXPECT_FALSE(k.geometry().foot_rot0.isIdentity(1e-3));
    std::mt19937 rng(6);
    for (int trial = 0; trial < 100; ++trial) {
        const Vector6d q = randomLegAngles(rng, k);
        const LegIkResult r = k.inverse(k.forward(q));
        EXPECT_LT((r.q - q).norm(), 1e-9);
    }
}

TEST(LegKinematics, UnreachableTargetsAreClampedAndReported) {
    const RobotModel m = RobotModel::fromUrdfFile(dataPath("test_biped.urdf"), kidJointOrder());
    const LegKinematics k = leg(m, "left");
    const LegGeometry& g = k.geometry();
    // Sole 10 cm below the straight-leg reach, foot tilted.
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d ankle_target =
        g.hip_point_m + Eigen::Vector3d(0.05, 0.0, -(g.maxReach() + 0.1));
    T.translation() = ankle_target + T.linear() * g.sole_from_ankle_m;
    const LegIkResult r = k.inverse(T);
    EXPECT_FALSE(r.reachable);
    const double d = (ankle_target - g.hip_point_m).norm();
    EXPECT_NEAR(r.reach_error_m, d - g.maxReach(), 1e-12);
    const Eigen::Isometry3d achieved = k.forward(r.q);
    EXPECT_TRUE(achieved.linear().isApprox(T.linear(), 1e-12));  // orientation kept exactly
    // The ankle lies on the hip-to-target line at the maximum reach.
    const Eigen::Vector3d a = k.anklePoint(r.q);
    EXPECT_NEAR((a - g.hip_point_m).norm(), g.maxReach(), 1e-12);
    EXPECT_LT(
        ((a - g.hip_point_m).normalized() - (ankle_target - g.hip_point_m).normalized()).norm(),
        1e-9);
    // Too close: the hip-ankle distance cannot go below |L1 - L2|; knee fully folded.
    T.translation() = g.hip_point_m + T.linear() * g.sole_from_ankle_m +
                      Eigen::Vector3d(0, 0, -1e-5);  // d_min = L2 - L1 = 7.6e-5 m
    const LegIkResult close = k.inverse(T);
    EXPECT_FALSE(close.reachable);
    EXPECT_LT(close.reach_error_m, 0.0);
    EXPECT_FALSE(close.within_limits);  // needs ~pi of knee, the URDF allows 2.6
    // Exactly straight (collinear) thigh and shank targets stay reachable despite rounding.
    const LegKinematics straight(LegGeometry{.hip_point_m = Eigen::Vector3d(0, 0.05, -0.1)});
    Eigen::Isometry3d Ts = Eigen::Isometry3d::Identity();
    Ts.translation() = Eigen::Vector3d(0, 0.05, -0.1 - 0.4 - 0.039);
    const LegIkResult rs = straight.inverse(Ts);
    EXPECT_TRUE(rs.reachable);
    EXPECT_LT(rs.q.norm(), 1e-7);
}

TEST(LegKinematics, RejectsGeometryTheClosedFormCannotSolve) {
    const std::string base = readFile(dataPath("test_biped.urdf"));
    auto errorFor = [](const std::string& urdf) -> std::string {
        const RobotModel m = RobotModel::fromUrdfString(urdf, kidJointOrder());
        try {
            leg(m, "left");
        } catch (const std::runtime_error& e) {
            return e.what();
        }
        return "<no exception>";
    };
    // Hip pitch 1 cm below the hip roll axis.
    std::string urdf = base;
    size_t pos = urdf.find("<joint name=\"left_hip_pitch\"");
    pos = urdf.find("<origin xyz=\"0 0 0\"", pos);
    urdf.replace(pos, 19, "<origin xyz=\"0 0 -0.01\"");
    EXPECT_NE(errorFor(urdf).find("hip roll and hip pitch axes do not intersect (off by 0.01"),
              std::string::npos)
        << errorFor(urdf);
    // Hip roll 1 cm forward of the yaw axis.
    urdf = base;
    pos = urdf.find("<joint name=\"left_hip_roll\"");
    pos = urdf.find("<origin xyz=\"0 0 -0.0438\"", pos);
    urdf.replace(pos, 25, "<origin xyz=\"0.01 0 -0.0438\"");
    EXPECT_NE(errorFor(urdf).find("hip yaw axis does not pass through"), std::string::npos)
        << errorFor(urdf);
    // Knee 1 cm outwards: lateral offset between hip and ankle.
    urdf = base;
    pos = urdf.find("<joint name=\"left_knee_pitch\"");
    pos = urdf.find("<origin xyz=\"0 0 -0.2\"", pos);
    urdf.replace(pos, 22, "<origin xyz=\"0 0.01 -0.2\"");
    EXPECT_NE(errorFor(urdf).find("laterally offset"), std::string::npos) << errorFor(urdf);
    // Ankle roll 1 cm below the ankle pitch.
    urdf = base;
    pos = urdf.find("<joint name=\"left_ankle_roll\"");
    pos = urdf.find("<origin xyz=\"0 0 0\"", pos);
    urdf.replace(pos, 19, "<origin xyz=\"0 0 -0.01\"");
    EXPECT_NE(errorFor(urdf).find("ankle pitch and ankle roll axes do not intersect"),
              std::string::npos);
    // Wrong joint names / order.
    const RobotModel m = RobotModel::fromUrdfString(base, kidJointOrder());
    LegJointNames names = LegJointNames::withPrefix("left_");
    std::swap(names.names[4], names.names[5]);
    try {
        LegKinematics::fromModel(m, names, LegKinematicsParams{.foot_link = "left_foot"});
        ADD_FAILURE();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("found left_hip_yaw, left_hip_roll"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(LegKinematics::fromModel(m, names, LegKinematicsParams{.foot_link = "nope"}),
                 std::runtime_error);
}

// ---- the kid-size robot (config/robots/kid/robot.urdf) ------------------------------------------

std::string kidUrdf() {
    return std::string(STRIDE_SOURCE_DIR) + "/config/robots/kid/robot.urdf";
}

TEST(KidRobot, ModelMatchesTheDesignFigures) {
    ASSERT_TRUE(std::filesystem::exists(kidUrdf())) << kidUrdf() << ": the committed robot";
    const RobotModel m = RobotModel::fromUrdfFile(kidUrdf(), kidJointOrder());
    EXPECT_EQ(m.numDofs(), 18);
    EXPECT_EQ(m.link(m.rootLink()).name, "trunk");
    // DESIGN.md §4: about 6.5 kg, thigh and shank 0.20 m, hip width 0.11 m, sole 0.039 m below.
    EXPECT_NEAR(m.totalMass(), 6.5, 0.3);
    const LegKinematics l = leg(m, "left");
    const LegKinematics r = leg(m, "right");
    for (const LegKinematics* k : {&l, &r}) {
        EXPECT_NEAR(k->geometry().thighLength(), 0.20, 1e-9);
        EXPECT_NEAR(k->geometry().shankLength(), 0.20, 1e-9);
    }
    EXPECT_NEAR(l.geometry().hip_point_m.y() - r.geometry().hip_point_m.y(), 0.11, 1e-9);
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(18);
    const double sole_z = l.forward(Vector6d::Zero()).translation().z();
    const double ankle_z = m.linkPose(q0, m.linkIndex("left_foot")).translation().z();
    EXPECT_NEAR(ankle_z - sole_z, 0.039, 1e-12);
    // Mirror symmetry of the legs at zero pose.
    EXPECT_TRUE(l.geometry()
                    .hip_point_m.cwiseProduct(Eigen::Vector3d(1, -1, 1))
                    .isApprox(r.geometry().hip_point_m, 1e-12));
}

TEST(KidRobot, LegIkRoundTrips) {
    ASSERT_TRUE(std::filesystem::exists(kidUrdf())) << kidUrdf() << ": the committed robot";
    const RobotModel m = RobotModel::fromUrdfFile(kidUrdf(), kidJointOrder());
    expectRoundTrips(m, leg(m, "left"), 7);
    expectRoundTrips(m, leg(m, "right"), 8);
}

}  // namespace
}  // namespace stride::model
