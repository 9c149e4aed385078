#include "stride/model/kid_robot.hpp"
#include "stride/model/robot_model.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace stride::model {
namespace {

using testing::dataPath;
using testing::randomConfiguration;
using testing::randomVector;
using testing::vee;

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

template <typename F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "<no exception>";
}

TEST(RobotModel, LoadsTestBiped) {
    const RobotModel m = RobotModel::fromUrdfFile(dataPath("test_biped.urdf"), kidJointOrder());
    EXPECT_EQ(m.name(), "test_biped");
    EXPECT_EQ(m.numDofs(), 18);
    EXPECT_EQ(m.numLinks(), 21);
    EXPECT_EQ(m.numJoints(), 20);
    EXPECT_EQ(m.link(m.rootLink()).name, "trunk");
    const auto names = kidJointOrder();
    for (int i = 0; i < 18; ++i) {
        EXPECT_EQ(m.jointNames()[static_cast<size_t>(i)], names[static_cast<size_t>(i)]);
        EXPECT_EQ(m.jointIndex(names[static_cast<size_t>(i)]), i);
        EXPECT_EQ(m.dofJoint(i).name, names[static_cast<size_t>(i)]);
    }
    double mass = 0.0;
    for (const auto& l : m.links()) mass += l.mass_kg;
    EXPECT_NEAR(m.totalMass(), mass, 1e-12);
    EXPECT_NEAR(m.totalMass(),
                1.8 + 0.45 + 2 * (0.1077 + 0.359 + 0.383 + 0.205 + 0.358 + 0.149) +
                    2 * (0.05 + 0.258 + 0.235),
                1e-9);
    // Limits, with the mirrored roll limits of the right leg.
    EXPECT_DOUBLE_EQ(m.dofJoint(m.jointIndex("left_knee_pitch")).lower_rad, 0.0);
    EXPECT_DOUBLE_EQ(m.dofJoint(m.jointIndex("right_hip_roll")).upper_rad, 0.8);
    EXPECT_DOUBLE_EQ(m.dofJoint(m.jointIndex("left_elbow_pitch")).upper_rad, 0.0);
    EXPECT_EQ(m.findJoint("head_fixed"), -1);
    EXPECT_GE(m.findJointAny("head_fixed"), 0);
}

TEST(RobotModel, DefaultJointOrderIsDepthFirstSortedAndComplete) {
    const RobotModel m = RobotModel::fromUrdfFile(dataPath("test_tree.urdf"));
    ASSERT_EQ(m.numDofs(), 6);
    const std::vector<std::string> expected = {"j1", "j2", "j3", "k1", "k2", "k3"};
    EXPECT_EQ(m.jointNames(), expected);
    EXPECT_TRUE(std::isinf(m.dofJoint(m.jointIndex("j2")).upper_rad));  // continuous
    EXPECT_EQ(m.link(m.linkIndex("massless")).mass_kg, 0.0);
}

TEST(RobotModel, ErrorsNameTheProblem) {
    EXPECT_NE(errorOf([] {
                  RobotModel::fromUrdfFile("/nonexistent/robot.urdf");
              }).find("cannot open URDF file '/nonexistent/robot.urdf'"),
              std::string::npos);
    EXPECT_NE(errorOf([] {
                  RobotModel::fromUrdfString("<robot name='x'><link name='a'>", {}, "bad.urdf");
              }).find("'bad.urdf' is malformed"),
              std::string::npos);
    const std::string prismatic =
        "<robot name='p'><link name='a'/><link name='b'/>"
        "<joint name='slide' type='prismatic'><parent link='a'/><child link='b'/>"
        "<axis xyz='1 0 0'/><limit lower='0' upper='1' effort='1' velocity='1'/></joint></robot>";
    const std::string err = errorOf([&] { RobotModel::fromUrdfString(prismatic, {}, "p.urdf"); });
    EXPECT_NE(err.find("joint 'slide' has type 'prismatic'"), std::string::npos) << err;
    const std::string floating =
        "<robot name='f'><link name='a'/><link name='b'/>"
        "<joint name='free' type='floating'><parent link='a'/><child link='b'/></joint></robot>";
    EXPECT_NE(errorOf([&] { RobotModel::fromUrdfString(floating); }).find("'floating'"),
              std::string::npos);
    const std::string tree = readFile(dataPath("test_tree.urdf"));
    EXPECT_NE(errorOf([&] {
                  RobotModel::fromUrdfString(tree, {"j1", "j2"});
              }).find("misses revolute joint(s) j3, k1, k2, k3"),
              std::string::npos);
    EXPECT_NE(errorOf([&] {
                  RobotModel::fromUrdfString(tree, {"j1", "nope"});
              }).find("'nope'"),
              std::string::npos);
    EXPECT_NE(errorOf([&] {
                  RobotModel::fromUrdfString(tree, {"j1", "j1"});
              }).find("twice"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { RobotModel::fromUrdfString(tree, {"a2_tip_fixed"}); }).find("is fixed"),
              std::string::npos);
    const RobotModel m = RobotModel::fromUrdfString(tree);
    EXPECT_NE(errorOf([&] { m.linkIndex("foot"); }).find("no link named 'foot' (links: base"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { m.jointIndex("a2_tip_fixed"); }).find("no revolute joint"),
              std::string::npos);
    EXPECT_NE(errorOf([&] {
                  m.centerOfMass(Eigen::VectorXd::Zero(3));
              }).find("q has size 3, the model has 6"),
              std::string::npos);
}

TEST(RobotModel, ZeroPoseForwardKinematicsOfTheBiped) {
    const RobotModel m = RobotModel::fromUrdfFile(dataPath("test_biped.urdf"), kidJointOrder());
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(18);
    const Eigen::Isometry3d lf = m.linkPose(q, m.linkIndex("left_foot"));
    EXPECT_TRUE(lf.translation().isApprox(
        Eigen::Vector3d(-0.02025 + 0.0055, 0.055, -0.08 - 0.0438 - 0.4), 1e-12));
    EXPECT_TRUE(lf.linear().isIdentity(1e-15));
    const Eigen::Isometry3d rf_in_lf =
        m.linkPose(q, m.linkIndex("right_foot"), m.linkIndex("left_foot"));
    EXPECT_TRUE(rf_in_lf.translation().isApprox(Eigen::Vector3d(0, -0.11, 0), 1e-12));
    // Knee bent by +0.5 rad moves the ankle backwards (right-hand rule about +y).
    Eigen::VectorXd qk = q;
    qk[m.jointIndex("left_knee_pitch")] = 0.5;
    EXPECT_LT(m.linkPose(qk, m.linkIndex("left_foot")).translation().x(),
              lf.translation().x() - 0.05);
}

TEST(RobotModel, ForwardKinematicsIsConsistentAcrossFrames) {
    std::mt19937 rng(1);
    for (const char* file : {"test_tree.urdf", "test_biped.urdf"}) {
        const RobotModel m = RobotModel::fromUrdfFile(dataPath(file));
        for (int trial = 0; trial < 5; ++trial) {
            const Eigen::VectorXd q = randomConfiguration(rng, m, 1.5);
            const auto poses = m.forwardKinematics(q);
            for (int frame = 0; frame < m.numLinks(); ++frame) {
                const auto rel = m.forwardKinematics(q, frame);
                const Eigen::Isometry3d Tf_inv = poses[static_cast<size_t>(frame)].inverse();
                for (int l = 0; l < m.numLinks(); ++l) {
                    const Eigen::Isometry3d expected = Tf_inv * poses[static_cast<size_t>(l)];
                    EXPECT_TRUE(rel[static_cast<size_t>(l)].isApprox(expected, 1e-12))
                        << file << " " << frame << " " << l;
                    EXPECT_TRUE(m.linkPose(q, l, frame).isApprox(expected, 1e-12));
                }
                const Eigen::Vector3d com = m.centerOfMass(q, frame);
                EXPECT_TRUE(com.isApprox(Tf_inv * m.centerOfMass(q), 1e-12));
            }
        }
    }
}

TEST(RobotModel, CenterOfMassMatchesDefinition) {
    const RobotModel m = RobotModel::fromUrdfFile(dataPath("test_tree.urdf"));
    std::mt19937 rng(2);
    const Eigen::VectorXd q = randomConfiguration(rng, m);
    const auto poses = m.forwardKinematics(q);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int l = 0; l < m.numLinks(); ++l)
        sum += m.link(l).mass_kg * (poses[static_cast<size_t>(l)] * m.link(l).com_m);
    EXPECT_TRUE(m.centerOfMass(q).isApprox(sum / m.totalMass(), 1e-14));
}

TEST(RobotModel, FrameJacobiansMatchFiniteDifferences) {
    std::mt19937 rng(3);
    const double h = 1e-6;
    for (const char* file : {"test_tree.urdf", "test_biped.urdf"}) {
        const RobotModel m = RobotModel::fromUrdfFile(dataPath(file));
        for (int trial = 0; trial < 3; ++trial) {
            const Eigen::VectorXd q = randomConfiguration(rng, m, 1.5);
            for (int frame = 0; frame < m.numLinks(); frame += 3) {
                for (int l = 0; l < m.numLinks(); ++l) {
                    const Eigen::Vector3d pt = randomVector(rng, 3, 0.1);
                    const Eigen::MatrixXd J = m.frameJacobian(q, l, frame, pt);
                    for (int i = 0; i < m.numDofs(); ++i) {
                        Eigen::VectorXd qp = q, qm = q;
                        qp[i] += h;
                        qm[i] -= h;
                        const Eigen::Isometry3d Tp = m.linkPose(qp, l, frame);
                        const Eigen::Isometry3d Tm = m.linkPose(qm, l, frame);
                        const Eigen::Vector3d dv = (Tp * pt - Tm * pt) / (2 * h);
                        const Eigen::Matrix3d dR = (Tp.linear() - Tm.linear()) / (2 * h);
                        const Eigen::Vector3d dw =
                            vee(dR * m.linkPose(q, l, frame).linear().transpose());
                        EXPECT_LT((J.block<3, 1>(0, i) - dv).norm(), 1e-8)
                            << file << " frame " << frame << " link " << l << " dof " << i;
                        EXPECT_LT((J.block<3, 1>(3, i) - dw).norm(), 1e-8);
                    }
                }
            }
        }
    }
}

TEST(RobotModel, ComJacobianAndVelocityMatchFiniteDifferences) {
    std::mt19937 rng(4);
    const double h = 1e-6;
    for (const char* file : {"test_tree.urdf", "test_biped.urdf"}) {
        const RobotModel m = RobotModel::fromUrdfFile(dataPath(file));
        for (int frame = 0; frame < m.numLinks(); ++frame) {
            const Eigen::VectorXd q = randomConfiguration(rng, m, 1.5);
            const Eigen::VectorXd qd = randomVector(rng, m.numDofs(), 2.0);
            const Eigen::MatrixXd J = m.comJacobian(q, frame);
            for (int i = 0; i < m.numDofs(); ++i) {
                Eigen::VectorXd qp = q, qm = q;
                qp[i] += h;
                qm[i] -= h;
                const Eigen::Vector3d d =
                    (m.centerOfMass(qp, frame) - m.centerOfMass(qm, frame)) / (2 * h);
                EXPECT_LT((J.col(i) - d).norm(), 1e-9)
                    << file << " frame " << frame << " dof " << i;
            }
            // Velocity along the trajectory q(t) = q + t qd.
            const Eigen::Vector3d v_fd =
                (m.centerOfMass(q + h * qd, frame) - m.centerOfMass(q - h * qd, frame)) / (2 * h);
            EXPECT_LT((m.centerOfMassVelocity(q, qd, frame) - v_fd).norm(), 1e-8);
        }
    }
}

}  // namespace
}  // namespace stride::model
