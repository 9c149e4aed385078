// The adult-size biped of the steering paper (config/robots/adult): the URDF against Tables 1-2
// as robot.yaml reads them (masses, lengths, foot, DOF, CoM), robot.yaml's torque limits against
// the URDF efforts, and the reading of eq. (8), theta = q3 + q4 / 2, on the model.
#include "stride/common/config.hpp"
#include "stride/model/robot_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace stride::model {
namespace {

const std::string kDir = std::string(STRIDE_SOURCE_DIR) + "/config/robots/adult";

const common::Config& robotYaml() {
    static const common::Config c = common::Config::loadFile(kDir + "/robot.yaml");
    return c;
}

std::vector<std::string> jointOrder() {
    return robotYaml().get<std::vector<std::string>>("joints");
}

const RobotModel& adult() {
    static const RobotModel m = RobotModel::fromUrdfFile(kDir + "/robot.urdf", jointOrder());
    return m;
}

double mass(const std::string& link) {
    return adult().link(adult().linkIndex(link)).mass_kg;
}

Eigen::VectorXd haltPose() {
    const auto pos = robotYaml().section("halt_pose").section("positions_rad");
    Eigen::VectorXd q(adult().numDofs());
    for (int i = 0; i < q.size(); ++i) q[i] = pos.get<double>(adult().jointNames()[i]);
    return q;
}

TEST(AdultRobot, HasTheFourteenJointsOfThePaper) {
    const RobotModel& m = adult();
    EXPECT_EQ(m.name(), "stride_adult");
    ASSERT_EQ(m.numDofs(), 14);
    // 3-DOF hips (yaw z, roll x, pitch y), 1-DOF knee (y), 3-DOF ankles (pitch y, roll x, yaw z).
    const std::vector<std::pair<std::string, Eigen::Vector3d>> leg = {
        {"hip_yaw", Eigen::Vector3d::UnitZ()},     {"hip_roll", Eigen::Vector3d::UnitX()},
        {"hip_pitch", Eigen::Vector3d::UnitY()},   {"knee_pitch", Eigen::Vector3d::UnitY()},
        {"ankle_pitch", Eigen::Vector3d::UnitY()}, {"ankle_roll", Eigen::Vector3d::UnitX()},
        {"ankle_yaw", Eigen::Vector3d::UnitZ()}};
    for (const std::string side : {"left_", "right_"}) {
        for (const auto& [name, axis] : leg) {
            const int i = m.jointIndex(side + name);
            EXPECT_TRUE(m.dofJoint(i).axis.isApprox(axis)) << side + name;
        }
    }
}

TEST(AdultRobot, SegmentMassesAreTable2) {
    for (const std::string s : {"left_", "right_"}) {
        // The intermediate links of the 3-DOF joints are part of their segment (robot.yaml).
        EXPECT_NEAR(mass(s + "thigh") + mass(s + "hip_yaw_link") + mass(s + "hip_roll_link"), 5.025,
                    1e-9);
        EXPECT_NEAR(mass(s + "shin") + mass(s + "ankle_pitch_link") + mass(s + "ankle_roll_link"),
                    2.188, 1e-9);
        EXPECT_NEAR(mass(s + "foot"), 0.678, 1e-9);
    }
    EXPECT_NEAR(mass("trunk"), 24.97, 1e-9);
    EXPECT_NEAR(adult().totalMass(), 40.752, 1e-9);
    EXPECT_NEAR(adult().totalMass(), robotYaml().section("robot").get<double>("total_mass_kg"),
                1e-9);
}

TEST(AdultRobot, LengthsAreTable1) {
    const RobotModel& m = adult();
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(m.numDofs());
    const int trunk = m.linkIndex("trunk");
    for (const std::string s : {"left_", "right_"}) {
        const double side = s == "left_" ? 1.0 : -1.0;
        const Eigen::Vector3d hip =
            m.linkPose(q0, m.linkIndex(s + "hip_roll_link"), trunk).translation();
        const Eigen::Vector3d knee = m.linkPose(q0, m.linkIndex(s + "shin"), trunk).translation();
        const Eigen::Vector3d ankle = m.linkPose(q0, m.linkIndex(s + "foot"), trunk).translation();
        EXPECT_NEAR(hip.y(), side * 0.095, 1e-12);         // d8 = 0.190 between the hips
        EXPECT_NEAR((knee - hip).norm(), 0.392, 1e-12);    // thigh d5 = d11
        EXPECT_NEAR((ankle - knee).norm(), 0.392, 1e-12);  // shin d4 = d12
    }
    // The sole (Lp x lp, l1 below the ankle) as robot.yaml states it; the simulator test checks
    // the URDF's foot box against the same numbers (AdultWorld.FootCornersAreTheSoleCorners).
    const auto r = robotYaml().section("robot");
    const auto size = r.getVector("foot_size_m", 3, {});
    const auto centre = r.getVector("foot_centre_offset_m", 3, {});
    EXPECT_DOUBLE_EQ(size[0], 0.207);
    EXPECT_DOUBLE_EQ(size[1], 0.08);
    EXPECT_NEAR(centre[2] - 0.5 * size[2], -0.05925, 1e-12);
    EXPECT_DOUBLE_EQ(r.get<double>("sole_below_ankle_m"), 0.05925);
}

TEST(AdultRobot, CentreOfMassIsTheHandSumOfTheSegments) {
    const RobotModel& m = adult();
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(m.numDofs());
    // Heights above the trunk origin (the hip line), zero pose, from robot.yaml's reading:
    // torso CoM +0.185; hip links 0; thigh CoM -0.17; shin CoM -0.392 - 0.17; ankle links -0.784;
    // foot CoM 0.01 above the sole, the sole 0.05925 below the ankle.
    const double thigh = 5.025 - 0.2, shin = 2.188 - 0.1;
    const double z_sum = 24.97 * 0.185 + 2.0 * (thigh * -0.17 + shin * (-0.392 - 0.17) +
                                                0.1 * -0.784 + 0.678 * (-0.784 - 0.05925 + 0.01));
    const Eigen::Vector3d com = m.centerOfMass(q0, m.linkIndex("trunk"));
    EXPECT_NEAR(com.z(), z_sum / 40.752, 1e-9);
    EXPECT_NEAR(com.y(), 0.0, 1e-12);
    EXPECT_NEAR(com.x(), 2.0 * 0.678 * 0.02 / 40.752, 1e-9);  // the soles reach 0.02 m forward
    // In the halt pose the CoM is above the feet: within 2 cm of the ankles in x, in the middle.
    const Eigen::Vector3d c_foot = m.centerOfMass(haltPose(), m.linkIndex("left_foot"));
    EXPECT_LT(std::abs(c_foot.x()), 0.02);
    EXPECT_NEAR(c_foot.y(), -0.095, 1e-9);
    EXPECT_GT(c_foot.z(), 0.7);
}

TEST(AdultRobot, TorqueLimitsOfRobotYamlAreTheUrdfEfforts) {
    const RobotModel& m = adult();
    const auto groups = robotYaml().section("servo").section("groups");
    std::map<std::string, double> limit;
    for (const auto& kv : groups.node()) {
        const auto g = groups.section(kv.first.as<std::string>());
        for (const auto& j : g.get<std::vector<std::string>>("joints"))
            limit[j] = g.get<double>("max_torque_nm");
    }
    ASSERT_EQ(static_cast<int>(limit.size()), m.numDofs());
    for (int i = 0; i < m.numDofs(); ++i) {
        EXPECT_DOUBLE_EQ(m.dofJoint(i).effort_limit_nm, limit.at(m.jointNames()[i]))
            << m.jointNames()[i];
    }
    EXPECT_EQ(robotYaml().section("servo").get<std::string>("control_mode"), "torque");
}

// eq. (8): theta = q3 + q4 / 2 with q3 = -ankle_pitch, q4 = -knee_pitch of the stance leg (the
// paper's angles run from the stance foot, the URDF's from the trunk; robot.yaml) is the pitch of
// the ankle -> hip line in the stance foot frame, for any knee bend, because thigh = shin.
TEST(AdultRobot, ThetaOfEquation8IsTheVirtualStanceLegAngle) {
    const RobotModel& m = adult();
    const int foot = m.linkIndex("right_foot");
    for (double knee : {0.1, 0.4, 0.9}) {
        for (double theta : {-0.3, 0.0, 0.25}) {
            Eigen::VectorXd q = haltPose();
            q[m.jointIndex("right_knee_pitch")] = knee;
            q[m.jointIndex("right_ankle_pitch")] = -theta - 0.5 * knee;  // theta = -(a + k / 2)
            q[m.jointIndex("right_hip_pitch")] = 0.3;  // the trunk's pitch does not matter
            const Eigen::Vector3d hip =
                m.linkPose(q, m.linkIndex("right_hip_roll_link"), foot).translation();
            EXPECT_NEAR(std::atan2(hip.x(), hip.z()), theta, 1e-12) << knee << " " << theta;
            EXPECT_NEAR(hip.norm(), 2.0 * 0.392 * std::cos(0.5 * knee), 1e-12);
        }
    }
    // Halt pose: trunk upright, virtual legs vertical (theta = 0).
    const Eigen::VectorXd q = haltPose();
    EXPECT_NEAR(q[m.jointIndex("right_ankle_pitch")] + 0.5 * q[m.jointIndex("right_knee_pitch")],
                0.0, 1e-12);
    EXPECT_TRUE(m.linkPose(q, m.linkIndex("trunk"), foot).linear().isIdentity(1e-12));
}

}  // namespace
}  // namespace stride::model
