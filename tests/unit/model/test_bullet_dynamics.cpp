// RNEA checked against Bullet's articulated-body forward dynamics (btMultiBody, double precision):
// torques from inverseDynamics(q, qd, qdd) fed to Bullet must give back qdd.
#include "stride/model/kid_robot.hpp"
#include "stride/model/robot_model.hpp"
#include "test_helpers.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLink.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <fstream>
#include <memory>
#include <sstream>

namespace stride::model {
namespace {

using testing::dataPath;
using testing::randomConfiguration;
using testing::randomVector;

btVector3 bt(const Eigen::Vector3d& v) {
    return btVector3(v.x(), v.y(), v.z());
}
Eigen::Vector3d eig(const btVector3& v) {
    return Eigen::Vector3d(v.x(), v.y(), v.z());
}
btMatrix3x3 bt(const Eigen::Matrix3d& m) {
    return btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1),
                       m(2, 2));
}
btQuaternion btRot(const Eigen::Matrix3d& m) {
    btQuaternion q;
    bt(m).getRotation(q);
    return q;
}

// Bullet wants each body frame at its CoM along the principal axes.
struct Principal {
    Eigen::Matrix3d R;  // principal axes in link coordinates
    Eigen::Vector3d diag;
    Eigen::Vector3d com;
};
Principal principal(const LinkInfo& l) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(l.inertia_com_kgm2);
    Principal p{es.eigenvectors(), es.eigenvalues(), l.com_m};
    if (p.R.determinant() < 0) p.R.col(2) *= -1.0;
    return p;
}

// The model rooted at its URDF root (links are stored parents first, root = 0), fixed base with
// the root link frame at pose T_world_root.
std::unique_ptr<btMultiBody> makeMultiBody(const RobotModel& m,
                                           const Eigen::Isometry3d& T_world_root) {
    std::vector<Principal> pr;
    for (const auto& l : m.links()) pr.push_back(principal(l));
    const Principal& b = pr[0];
    auto mb =
        std::make_unique<btMultiBody>(m.numLinks() - 1, m.link(0).mass_kg, bt(b.diag), true, false);
    for (int l = 1; l < m.numLinks(); ++l) {
        const JointInfo& j = m.joints()[static_cast<size_t>(m.link(l).parent_joint)];
        const Principal& pp = pr[static_cast<size_t>(j.parent_link)];
        const Principal& pc = pr[static_cast<size_t>(l)];
        const Eigen::Matrix3d rot_parent_to_this =
            pc.R.transpose() * j.origin.linear().transpose() * pp.R;
        const Eigen::Vector3d parent_com_to_pivot =
            pp.R.transpose() * (j.origin.translation() - pp.com);
        const Eigen::Vector3d pivot_to_com = pc.R.transpose() * pc.com;
        const double mass = m.link(l).mass_kg;
        if (j.type == JointType::kRevolute) {
            mb->setupRevolute(l - 1, mass, bt(pc.diag), j.parent_link - 1,
                              btRot(rot_parent_to_this),
                              bt(Eigen::Vector3d(pc.R.transpose() * j.axis)),
                              bt(parent_com_to_pivot), bt(pivot_to_com), true);
        } else {
            mb->setupFixed(l - 1, mass, bt(pc.diag), j.parent_link - 1, btRot(rot_parent_to_this),
                           bt(parent_com_to_pivot), bt(pivot_to_com), true);
        }
    }
    mb->finalizeMultiDof();
    Eigen::Isometry3d T_world_base = T_world_root;
    T_world_base.translation() += T_world_root.linear() * b.com;
    T_world_base.linear() = T_world_root.linear() * b.R;
    btTransform tr;
    tr.setOrigin(bt(Eigen::Vector3d(T_world_base.translation())));
    tr.setBasis(bt(Eigen::Matrix3d(T_world_base.linear())));
    mb->setBaseWorldTransform(tr);
    mb->setLinearDamping(0.0);
    mb->setAngularDamping(0.0);
    mb->setMaxCoordinateVelocity(1e12);
    mb->setUseGyroTerm(true);
    return mb;
}

int bulletIndex(const RobotModel& m, int dof) {
    return m.dofJoint(dof).child_link - 1;
}

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<RobotModel> bulletModels() {
    std::vector<RobotModel> models;
    models.push_back(RobotModel::fromUrdfFile(dataPath("test_biped.urdf"), kidJointOrder()));
    // Bullet's ABA divides by the joint-space inertia of each body: give the massless leaf a mass.
    std::string tree = readFile(dataPath("test_tree.urdf"));
    const std::string massless = "<link name=\"massless\">\n  </link>";
    const size_t pos = tree.find(massless);
    EXPECT_NE(pos, std::string::npos);
    tree.replace(
        pos, massless.size(),
        "<link name=\"massless\"><inertial><origin xyz=\"0.01 0.02 -0.03\"/><mass value=\"0.1\"/>"
        "<inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" iyy=\"2e-4\" iyz=\"0\" "
        "izz=\"1.5e-4\"/></inertial></link>");
    models.push_back(RobotModel::fromUrdfString(tree));
    return models;
}

TEST(BulletCrossCheck, ForwardKinematicsAgree) {
    std::mt19937 rng(30);
    for (const RobotModel& m : bulletModels()) {
        Eigen::Isometry3d T_wr = Eigen::Isometry3d::Identity();
        T_wr.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
        T_wr.translation() = Eigen::Vector3d(0.1, -0.2, 0.7);
        auto mb = makeMultiBody(m, T_wr);
        const Eigen::VectorXd q = randomConfiguration(rng, m, 1.5);
        for (int i = 0; i < m.numDofs(); ++i) mb->setJointPos(bulletIndex(m, i), q[i]);
        const auto poses = m.forwardKinematics(q);
        for (int l = 1; l < m.numLinks(); ++l) {
            const Eigen::Vector3d com = T_wr * (poses[static_cast<size_t>(l)] * m.link(l).com_m);
            const Eigen::Vector3d com_bt = eig(mb->localPosToWorld(l - 1, btVector3(0, 0, 0)));
            EXPECT_LT((com - com_bt).norm(), 1e-12) << m.name() << " link " << m.link(l).name;
        }
    }
}

TEST(BulletCrossCheck, InverseDynamicsInvertsBulletForwardDynamics) {
    std::mt19937 rng(31);
    for (const RobotModel& m : bulletModels()) {
        for (int trial = 0; trial < 4; ++trial) {
            const Eigen::Quaterniond world_from_root = Eigen::Quaterniond::UnitRandom();
            Eigen::Isometry3d T_wr = Eigen::Isometry3d::Identity();
            T_wr.linear() = world_from_root.toRotationMatrix();
            auto mb = makeMultiBody(m, T_wr);
            const int n = m.numDofs();
            const Eigen::VectorXd q = randomConfiguration(rng, m, 1.5);
            const Eigen::VectorXd qd = randomVector(rng, n, 3.0);
            const Eigen::VectorXd qdd = randomVector(rng, n, 10.0);
            const Eigen::Vector3d g_world(0, 0, -kStandardGravity_m_s2);
            const Eigen::VectorXd tau = m.inverseDynamics(
                m.rootLink(), q, qd, qdd, RobotModel::gravityInFrame(world_from_root));
            for (int i = 0; i < n; ++i) {
                mb->setJointPos(bulletIndex(m, i), q[i]);
                mb->setJointVel(bulletIndex(m, i), qd[i]);
            }
            mb->clearForcesAndTorques();
            for (int l = 1; l < m.numLinks(); ++l)
                mb->addLinkForce(l - 1, bt(Eigen::Vector3d(m.link(l).mass_kg * g_world)));
            for (int i = 0; i < n; ++i) mb->addJointTorque(bulletIndex(m, i), tau[i]);
            btAlignedObjectArray<btScalar> scratch_r;
            btAlignedObjectArray<btVector3> scratch_v;
            btAlignedObjectArray<btMatrix3x3> scratch_m;
            // With dt = 1 the velocity update is exactly qd + qdd.
            mb->computeAccelerationsArticulatedBodyAlgorithmMultiDof(
                1.0, scratch_r, scratch_v, scratch_m, false, false, false);
            Eigen::VectorXd qdd_bt(n);
            for (int i = 0; i < n; ++i) qdd_bt[i] = mb->getJointVel(bulletIndex(m, i)) - qd[i];
            EXPECT_LT((qdd_bt - qdd).norm(), 1e-8 * (1.0 + qdd.norm()))
                << m.name() << "\n bullet " << qdd_bt.transpose() << "\n wanted "
                << qdd.transpose();
        }
    }
}

}  // namespace
}  // namespace stride::model
