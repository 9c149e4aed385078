// URDF loading (kid robot), robot.yaml reading, and the errors for bad input.
#include <gtest/gtest.h>

#include "sim_test_util.hpp"
#include "stride/common/config.hpp"
#include "stride/sim/robot_description.hpp"

#include <Eigen/Eigenvalues>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

using namespace stride::sim;
using stride::sim::test::kidConfig;
using stride::sim::test::kidParams;
using stride::sim::test::kidUrdf;
using stride::sim::test::kidYaml;

namespace {

std::string simErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const SimError& e) {
        return e.what();
    }
    return "";
}

std::string writeTemp(const std::string& name, const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / ("stride_sim_" + name);
    std::ofstream(path) << text;
    return path.string();
}

const char* kTwoLinkUrdf = R"(<?xml version="1.0"?>
<robot name="two">
  <link name="base">
    <inertial><origin xyz="0 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="j1" type="JOINT_TYPE">
    <parent link="base"/><child link="arm"/><origin xyz="0 0 -0.1"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="3" velocity="5"/>
  </joint>
  <link name="arm">
    <inertial><origin xyz="0 0 -0.05"/><mass value="0.2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry>ARM_GEOMETRY</geometry></collision>
  </link>
</robot>)";

std::string twoLink(const std::string& type,
                    const std::string& geometry = "<box size=\"0.05 0.05 0.1\"/>") {
    std::string s = kTwoLinkUrdf;
    s.replace(s.find("JOINT_TYPE"), 10, type);
    s.replace(s.find("ARM_GEOMETRY"), 12, geometry);
    return s;
}

}  // namespace

TEST(RobotDescription, KidUrdfHasTheEighteenJointsInTheContributingOrder) {
    const RobotDescription d = loadRobotDescription(kidUrdf());
    EXPECT_EQ(d.bodies.size(), 19u);  // trunk (with head and imu merged) + 18 moving links
    EXPECT_EQ(d.bodies[0].link, "trunk");
    for (const auto& name : kidJointNames()) {
        const int b = d.bodyOfJoint(name);
        ASSERT_GT(b, 0) << name;
        const Body& body = d.bodies[static_cast<std::size_t>(b)];
        EXPECT_TRUE(body.has_limits) << name;
        EXPECT_LT(body.lower_rad, body.upper_rad) << name;
        const bool arm =
            name.find("shoulder") != std::string::npos || name.find("elbow") != std::string::npos;
        EXPECT_DOUBLE_EQ(body.effort_nm, arm ? 3.0 : 8.0) << name;
        EXPECT_GT(body.velocity_rad_s, 0.0) << name;
        // yaw = z, roll = x, pitch = y
        const Eigen::Vector3d expected_axis =
            name.find("yaw") != std::string::npos
                ? Eigen::Vector3d::UnitZ()
                : (name.find("roll") != std::string::npos ? Eigen::Vector3d::UnitX()
                                                          : Eigen::Vector3d::UnitY());
        EXPECT_TRUE(body.axis.isApprox(expected_axis)) << name;
    }
    EXPECT_EQ(kidConfig().joint_names, kidJointNames());
    // Merged fixed links keep their frames.
    EXPECT_EQ(d.frame("imu").body, 0);
    EXPECT_EQ(d.frame("head").body, 0);
    EXPECT_TRUE(
        d.frame("imu").body_to_frame.translation().isApprox(Eigen::Vector3d(-0.03, 0, 0.05)));
}

TEST(RobotDescription, TotalMassMatchesRobotYaml) {
    const RobotDescription d = loadRobotDescription(kidUrdf());
    EXPECT_NEAR(d.totalMass(), kidConfig().body.total_mass_kg, 0.005);
    EXPECT_NEAR(d.totalMass(), 6.43, 0.1);  // ~6.5 kg class
    // Trunk incl. head ~2.2 kg; the merged inertia stays positive definite.
    EXPECT_NEAR(d.bodies[0].mass_kg, 2.25, 1e-9);
    EXPECT_GT(d.bodies[0].inertia_kg_m2.eigenvalues().real().minCoeff(), 0.0);
}

TEST(RobotDescription, KidGeometryIsTheSpecifiedOne) {
    // Zero pose: sole 0.039 below the ankle, thigh and shank 0.20, hip yaw 0.08 below the trunk.
    World w(kidParams());
    w.reset(std::vector<double>(w.numJoints(), 0.0));
    const Eigen::Isometry3d trunk = w.linkPose("trunk");
    const Eigen::Vector3d hip = w.linkPose("left_hip_yaw_link").translation() - trunk.translation();
    EXPECT_TRUE(hip.isApprox(Eigen::Vector3d(-0.02, 0.055, -0.08), 1e-9));
    const double thigh =
        (w.linkPose("left_thigh").translation() - w.linkPose("left_shank").translation()).norm();
    const double shank =
        (w.linkPose("left_shank").translation() - w.linkPose("left_foot").translation()).norm();
    EXPECT_NEAR(thigh, 0.20, 1e-9);
    EXPECT_NEAR(shank, 0.20, 1e-9);
    const Truth t = w.truth();
    EXPECT_NEAR(w.linkPose("left_foot").translation().z() - t.feet[0].sole_pos_m.z(), 0.039, 1e-9);
    EXPECT_NEAR(t.feet[0].sole_pos_m.z(), 0.0, 1e-9);  // placed on the floor
    EXPECT_NEAR(t.base_pos_m.z(), 0.08 + 0.0438 + 0.40 + 0.039, 1e-9);
}

TEST(RobotDescription, MissingFileNamesThePath) {
    const std::string msg = simErrorOf([] { loadRobotDescription("/nonexistent/robot.urdf"); });
    EXPECT_NE(msg.find("/nonexistent/robot.urdf"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
    WorldParams p = kidParams();
    p.urdf_path = "/nonexistent/robot.urdf";
    EXPECT_NE(simErrorOf([&] { World w(p); }).find("not found"), std::string::npos);
}

TEST(RobotDescription, MalformedXmlSaysSoAndNamesTheFile) {
    const std::string path =
        writeTemp("malformed.urdf", "<robot name=\"x\"><link name=\"a\"></robot");
    const std::string msg = simErrorOf([&] { loadRobotDescription(path); });
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find("could not be parsed"), std::string::npos) << msg;
    const std::string not_urdf = writeTemp("not_urdf.urdf", "<html><body/></html>");
    EXPECT_NE(simErrorOf([&] { loadRobotDescription(not_urdf); }).find("could not be parsed"),
              std::string::npos);
}

TEST(RobotDescription, UnsupportedContentIsRejectedWithTheCulprit) {
    std::string msg = simErrorOf([] { parseRobotDescription(twoLink("prismatic"), "two.urdf"); });
    EXPECT_NE(msg.find("'j1'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unsupported type"), std::string::npos) << msg;
    msg = simErrorOf([] {
        parseRobotDescription(twoLink("revolute", "<mesh filename=\"arm.stl\"/>"), "two.urdf");
    });
    EXPECT_NE(msg.find("mesh"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'arm'"), std::string::npos) << msg;
    // A valid one loads, with the continuous joint unlimited.
    const RobotDescription d = parseRobotDescription(twoLink("continuous"), "two.urdf");
    ASSERT_EQ(d.bodies.size(), 2u);
    EXPECT_FALSE(d.bodies[1].has_limits);
    EXPECT_DOUBLE_EQ(d.totalMass(), 1.2);
}

TEST(RobotDescription, UnknownOrMissingJointNamesAreRejected) {
    WorldParams p = kidParams();
    p.joint_names[3] = "left_knee";
    std::string msg = simErrorOf([&] { World w(p); });
    EXPECT_NE(msg.find("'left_knee'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("joint_names[3]"), std::string::npos) << msg;

    p = kidParams();
    p.joint_names.pop_back();
    p.servos.pop_back();
    p.initial_joint_positions_rad.pop_back();
    msg = simErrorOf([&] { World w(p); });
    EXPECT_NE(msg.find("'right_elbow_pitch'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("missing"), std::string::npos) << msg;

    p = kidParams();
    p.imu_link = "imu_board";
    msg = simErrorOf([&] { World w(p); });
    EXPECT_NE(msg.find("'imu_board'"), std::string::npos) << msg;
}

TEST(RobotConfig, ReadsGroupsHaltPoseAndResolvesTheUrdf) {
    const RobotConfig& rc = kidConfig();
    EXPECT_EQ(rc.joint_names.size(), 18u);
    EXPECT_EQ(std::filesystem::path(rc.urdf_path),
              std::filesystem::path(kidUrdf()).lexically_normal());
    EXPECT_DOUBLE_EQ(rc.servos[0].max_torque_nm, 8.0);   // left_hip_yaw: leg group
    EXPECT_DOUBLE_EQ(rc.servos[12].max_torque_nm, 3.0);  // left_shoulder_pitch: arm group
    EXPECT_DOUBLE_EQ(rc.halt_positions_rad[3], 0.5);     // left knee
    // Halt pose: feet flat and trunk upright (hip + knee + ankle pitch = 0, roll cancels).
    for (std::size_t leg = 0; leg < 2; ++leg) {
        const std::size_t o = 6 * leg;
        EXPECT_NEAR(rc.halt_positions_rad[o + 2] + rc.halt_positions_rad[o + 3] +
                        rc.halt_positions_rad[o + 4],
                    0.0, 1e-12);
        EXPECT_NEAR(rc.halt_positions_rad[o + 1] + rc.halt_positions_rad[o + 5], 0.0, 1e-12);
    }
    const auto cmds = rc.haltCommands();
    EXPECT_TRUE(cmds[4].torque_enabled);
    EXPECT_DOUBLE_EQ(cmds[4].p_gain, 32.0);
}

TEST(RobotConfig, BadJointInTheHaltPoseNamesFileAndKey) {
    std::ifstream in(kidYaml());
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const std::string from = "    left_elbow_pitch: -0.3";
    text.replace(text.find(from), from.size(), "    left_elbow_pitch: -0.3\n    left_wrist: 0.1");
    const std::string path =
        (std::filesystem::temp_directory_path() / "stride_sim_bad_robot.yaml").string();
    std::ofstream(path) << text;
    try {
        loadRobotConfig(path);
        FAIL() << "no error";
    } catch (const stride::common::ConfigError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(path), std::string::npos) << msg;
        EXPECT_NE(msg.find("halt_pose.positions_rad.left_wrist"), std::string::npos) << msg;
    }
}
