#include "stride/model/feed_forward_torques.hpp"
#include "stride/model/kid_robot.hpp"
#include "stride/model/robot_model.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

namespace stride::model {
namespace {

using testing::dataPath;
using testing::randomConfiguration;
using testing::randomVector;

const Eigen::Vector3d kG(0.0, 0.0, -kStandardGravity_m_s2);

std::vector<RobotModel> testModels() {
    std::vector<RobotModel> models;
    models.push_back(RobotModel::fromUrdfFile(dataPath("test_tree.urdf")));
    models.push_back(RobotModel::fromUrdfFile(dataPath("test_biped.urdf"), kidJointOrder()));
    return models;
}

// Roots to test: every link of the small tree; trunk, feet and a hand of the biped.
std::vector<int> testRoots(const RobotModel& m) {
    if (m.name() == "test_biped") {
        return {m.linkIndex("trunk"), m.linkIndex("left_foot"), m.linkIndex("right_foot"),
                m.linkIndex("left_lower_arm"), m.linkIndex("right_shank")};
    }
    std::vector<int> all;
    for (int l = 0; l < m.numLinks(); ++l) all.push_back(l);
    return all;
}

// Potential energy with `root` fixed and gravity g given in the root frame.
double potential(const RobotModel& m, int root, const Eigen::VectorXd& q,
                 const Eigen::Vector3d& g) {
    return -m.totalMass() * g.dot(m.centerOfMass(q, root));
}

// Kinetic energy from the link velocities (root fixed): sum 1/2 m v_c^2 + 1/2 w' I w.
double kineticEnergy(const RobotModel& m, int root, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd) {
    double T = 0.0;
    for (int l = 0; l < m.numLinks(); ++l) {
        const LinkInfo& li = m.link(l);
        const Eigen::MatrixXd J = m.frameJacobian(q, l, root, li.com_m);
        const Eigen::Vector3d v = J.topRows<3>() * qd;
        const Eigen::Vector3d w = J.bottomRows<3>() * qd;
        const Eigen::Matrix3d R = m.linkPose(q, l, root).linear();
        const Eigen::Matrix3d I = R * li.inertia_com_kgm2 * R.transpose();
        T += 0.5 * li.mass_kg * v.squaredNorm() + 0.5 * w.dot(I * w);
    }
    return T;
}

TEST(Dynamics, MassMatrixIsSymmetricPositiveDefiniteAndGivesKineticEnergy) {
    std::mt19937 rng(10);
    for (const RobotModel& m : testModels()) {
        for (int root : testRoots(m)) {
            const Eigen::VectorXd q = randomConfiguration(rng, m, 1.5);
            const Eigen::MatrixXd M = m.massMatrix(root, q);
            EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm()) << m.name() << " root " << root;
            // The massless leaf joint (k3 of the tree) has a zero row: check PD on the rest.
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (M + M.transpose()));
            const bool has_massless = m.findLink("massless") >= 0;
            EXPECT_GT(es.eigenvalues()[has_massless ? 1 : 0], 1e-9) << m.name() << " root " << root;
            EXPECT_GT(es.eigenvalues()[0], -1e-12);
            const Eigen::VectorXd qd = randomVector(rng, m.numDofs(), 2.0);
            EXPECT_NEAR(0.5 * qd.dot(M * qd), kineticEnergy(m, root, q, qd), 1e-12);
        }
    }
}

TEST(Dynamics, GravityTorquesAreTheGradientOfPotentialEnergy) {
    std::mt19937 rng(11);
    const double h = 1e-6;
    for (const RobotModel& m : testModels()) {
        for (int root : testRoots(m)) {
            const Eigen::VectorXd q = randomConfiguration(rng, m, 1.5);
            const Eigen::Vector3d g = Eigen::Quaterniond::UnitRandom() * kG;
            const Eigen::VectorXd tau = m.gravityTorques(root, q, g);
            for (int i = 0; i < m.numDofs(); ++i) {
                Eigen::VectorXd qp = q, qm = q;
                qp[i] += h;
                qm[i] -= h;
                const double dV = (potential(m, root, qp, g) - potential(m, root, qm, g)) / (2 * h);
                EXPECT_NEAR(tau[i], dV, 1e-7) << m.name() << " root " << root << " dof " << i;
            }
        }
    }
}

TEST(Dynamics, VelocityTermsMatchTheLagrangian) {
    // C(q, qd) qd = dM/dt qd - 1/2 d/dq (qd' M qd), both by central differences of M(q).
    std::mt19937 rng(12);
    const double h = 1e-5;
    for (const RobotModel& m : testModels()) {
        for (int root : testRoots(m)) {
            const int n = m.numDofs();
            const Eigen::VectorXd q = randomConfiguration(rng, m, 1.5);
            const Eigen::VectorXd qd = randomVector(rng, n, 2.0);
            const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
            const Eigen::VectorXd c = m.inverseDynamics(root, q, qd, zero, Eigen::Vector3d::Zero());
            const Eigen::MatrixXd Mdot =
                (m.massMatrix(root, q + h * qd) - m.massMatrix(root, q - h * qd)) / (2 * h);
            Eigen::VectorXd dT(n);
            for (int i = 0; i < n; ++i) {
                Eigen::VectorXd qp = q, qm = q;
                qp[i] += h;
                qm[i] -= h;
                dT[i] =
                    0.5 *
                    (qd.dot(m.massMatrix(root, qp) * qd) - qd.dot(m.massMatrix(root, qm) * qd)) /
                    (2 * h);
            }
            const Eigen::VectorXd expected = Mdot * qd - dT;
            EXPECT_LT((c - expected).norm(), 1e-7 * (1.0 + expected.norm()))
                << m.name() << " root " << root;
        }
    }
}

TEST(Dynamics, InverseDynamicsIsLinearInAccelerationAndGravity) {
    std::mt19937 rng(13);
    for (const RobotModel& m : testModels()) {
        for (int root : testRoots(m)) {
            const int n = m.numDofs();
            const Eigen::VectorXd q = randomConfiguration(rng, m, 1.5);
            const Eigen::VectorXd qd = randomVector(rng, n, 2.0);
            const Eigen::VectorXd qdd = randomVector(rng, n, 5.0);
            const Eigen::Vector3d g = Eigen::Quaterniond::UnitRandom() * kG;
            const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
            const Eigen::VectorXd full = m.inverseDynamics(root, q, qd, qdd, g);
            const Eigen::VectorXd sum =
                m.massMatrix(root, q) * qdd +
                m.inverseDynamics(root, q, qd, zero, Eigen::Vector3d::Zero()) +
                m.gravityTorques(root, q, g);
            EXPECT_LT((full - sum).norm(), 1e-10 * (1.0 + full.norm()));
        }
    }
}

TEST(Dynamics, PowerBalance) {
    // d/dt (T + V) = qd' tau along the motion: check with tau from RNEA and a central difference.
    std::mt19937 rng(14);
    const double h = 1e-5;
    for (const RobotModel& m : testModels()) {
        const int root = m.rootLink();
        const int n = m.numDofs();
        const Eigen::VectorXd q = randomConfiguration(rng, m, 1.2);
        const Eigen::VectorXd qd = randomVector(rng, n, 1.5);
        const Eigen::VectorXd qdd = randomVector(rng, n, 3.0);
        const Eigen::VectorXd tau = m.inverseDynamics(root, q, qd, qdd, kG);
        auto energy = [&](double t) {
            const Eigen::VectorXd qt = q + t * qd + 0.5 * t * t * qdd;
            const Eigen::VectorXd qdt = qd + t * qdd;
            return kineticEnergy(m, root, qt, qdt) + potential(m, root, qt, kG);
        };
        EXPECT_NEAR((energy(h) - energy(-h)) / (2 * h), qd.dot(tau),
                    1e-6 * (1.0 + std::abs(qd.dot(tau))));
    }
}

TEST(Dynamics, GravityInFrame) {
    const Eigen::Quaterniond pitched(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
    const Eigen::Vector3d g = RobotModel::gravityInFrame(pitched);
    EXPECT_TRUE(g.isApprox(pitched.conjugate() * kG, 1e-15));
    EXPECT_GT(g.x(), 0.0);  // nose down: gravity points forwards in the trunk frame
    const RobotModel m = RobotModel::fromUrdfFile(dataPath("test_tree.urdf"));
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(m.numDofs(), 0.3);
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(m.numDofs());
    EXPECT_LT((m.inverseDynamics(2, q, z, z, pitched) - m.gravityTorques(2, q, g)).norm(), 1e-15);
}

TEST(FeedForwardTorques, CombinesTrunkInertiaWithWeightedSupportGravity) {
    const RobotModel m = RobotModel::fromUrdfFile(dataPath("test_biped.urdf"), kidJointOrder());
    const FeedForwardTorques ff(m);
    ASSERT_EQ(ff.numSupports(), 2);
    std::mt19937 rng(20);
    const int n = m.numDofs();
    const int trunk = m.linkIndex("trunk");
    const int lf = m.linkIndex("left_foot");
    const int rf = m.linkIndex("right_foot");
    for (int trial = 0; trial < 5; ++trial) {
        const Eigen::VectorXd q = randomConfiguration(rng, m, 1.0);
        const Eigen::VectorXd qd = randomVector(rng, n, 1.0);
        const Eigen::VectorXd qdd = randomVector(rng, n, 4.0);
        const Eigen::VectorXd inertial =
            m.inverseDynamics(trunk, q, qd, qdd, Eigen::Vector3d::Zero());
        const Eigen::VectorXd gl = m.gravityTorques(lf, q, m.linkPose(q, trunk, lf).linear() * kG);
        const Eigen::VectorXd gr = m.gravityTorques(rf, q, m.linkPose(q, trunk, rf).linear() * kG);
        EXPECT_LT((ff.supportGravityTorques(0, q) - gl).norm(), 1e-12);
        EXPECT_LT((ff.compute(q, qd, qdd, Eigen::Vector2d(1, 0)) - (inertial + gl)).norm(), 1e-12);
        EXPECT_LT(
            (ff.compute(q, qd, qdd, Eigen::Vector2d(0.3, 0.7)) - (inertial + 0.3 * gl + 0.7 * gr))
                .norm(),
            1e-12);
        // Normalised to sum to one; negative and NaN count as zero; all zero: no gravity.
        EXPECT_LT((ff.compute(q, qd, qdd, Eigen::Vector2d(2, 2)) - (inertial + 0.5 * gl + 0.5 * gr))
                      .norm(),
                  1e-12);
        EXPECT_LT((ff.compute(q, qd, qdd, Eigen::Vector2d(-1, 3)) - (inertial + gr)).norm(), 1e-12);
        EXPECT_LT(
            (ff.compute(q, qd, qdd, Eigen::Vector2d(std::nan(""), 1)) - (inertial + gr)).norm(),
            1e-12);
        EXPECT_LT((ff.compute(q, qd, qdd, Eigen::Vector2d(0, 0)) - inertial).norm(), 1e-12);
        // Arm torques do not depend on which foot carries the robot (gravity fixed in the trunk),
        // nor do the swing leg's: they equal the trunk-rooted gravity torques.
        const Eigen::VectorXd gt = m.gravityTorques(trunk, q, kG);
        for (int i = 12; i < 18; ++i) {
            EXPECT_NEAR(gl[i], gt[i], 1e-12);
            EXPECT_NEAR(gr[i], gt[i], 1e-12);
        }
        for (int i = 6; i < 12; ++i) EXPECT_NEAR(gl[i], gt[i], 1e-12);
        for (int i = 0; i < 6; ++i) EXPECT_NEAR(gr[i], gt[i], 1e-12);
    }
    EXPECT_THROW(ff.compute(Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n),
                            Eigen::VectorXd::Zero(n), Eigen::Vector3d(1, 0, 0)),
                 std::invalid_argument);
    EXPECT_THROW(FeedForwardTorques(m, FeedForwardTorqueParams{.support_links = {"nope"}}),
                 std::out_of_range);
}

TEST(FeedForwardTorques, StandingOnOneFootSupportsTheWholeWeight) {
    // Zero pose, standing on the left foot: the left ankle joints hold the rest of the robot,
    // whose weight has the moment sum_{l != foot} m_l (c_l - A) x g about the ankle point A. The
    // joint torque (ankle link on foot, URDF sign) equals that moment about the joint axis.
    const RobotModel m = RobotModel::fromUrdfFile(dataPath("test_biped.urdf"), kidJointOrder());
    const FeedForwardTorques ff(m);
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(18);
    const Eigen::VectorXd tau = ff.compute(q, q, q, Eigen::Vector2d(1, 0));
    const int foot = m.linkIndex("left_foot");
    const auto poses = m.forwardKinematics(q);
    const Eigen::Vector3d ankle = poses[static_cast<size_t>(foot)].translation();
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (int l = 0; l < m.numLinks(); ++l) {
        if (l == foot) continue;
        const Eigen::Vector3d c = poses[static_cast<size_t>(l)] * m.link(l).com_m;
        moment += (c - ankle).cross(m.link(l).mass_kg * kG);
    }
    EXPECT_GT(moment.x(), 0.5);  // the CoM is inboard (to the right) of the left ankle
    EXPECT_NEAR(tau[m.jointIndex("left_ankle_roll")], moment.x(), 1e-9);
    EXPECT_NEAR(tau[m.jointIndex("left_ankle_pitch")], moment.y(), 1e-9);
    const FeedForwardTorques off(m, FeedForwardTorqueParams{.gravity_enabled = false});
    EXPECT_LT(off.compute(q, q, q, Eigen::Vector2d(1, 0)).norm(), 1e-15);
}

}  // namespace
}  // namespace stride::model
