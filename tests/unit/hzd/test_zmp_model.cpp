// W and H of eq. (3)–(5) (steering paper) against finite differences of the full Newton–Euler
// model, and the ground wrench of eq. (1) against the rate of change of the whole-body momentum.
#include <gtest/gtest.h>

#include "stride/hzd/zmp_model.hpp"
#include "test_helpers.hpp"

namespace stride::hzd {
namespace {

using test::fixtureModel;
using test::fixtureRoles;
using test::randomVector;

const Eigen::Vector3d kGravity(0.0, 0.0, -model::kStandardGravity_m_s2);

TEST(ZmpModel, AffineFormMatchesFiniteDifferencesOfTheFullModel) {
    const auto& m = fixtureModel();
    const ZmpModel zm(m, test::kFixtureSoleHeight_m);
    const int stance = fixtureRoles().roles(stride::common::Side::kLeft).stance_foot_link;
    std::mt19937 rng(7);
    for (int trial = 0; trial < 5; ++trial) {
        const Eigen::VectorXd q = randomVector(rng, 14, 0.4);
        const Eigen::VectorXd qd = randomVector(rng, 14, 1.5);
        const Eigen::VectorXd qdd0 = randomVector(rng, 14, 5.0);
        const Eigen::Vector2d p = randomVector(rng, 2, 0.08);
        ZmpAffine a;
        zm.affine(stance, q, qd, kGravity, p, a);
        auto f = [&](const Eigen::VectorXd& qdd) {
            return zm.horizontalMoment(zm.wrench(stance, q, qd, qdd, kGravity), p);
        };
        // Central differences about a non-zero q̈ (eq. 5 uses unit steps from q̈ = 0).
        const double h = 1e-3;
        for (int i = 0; i < 14; ++i) {
            Eigen::VectorXd dp = qdd0, dm = qdd0;
            dp[i] += h;
            dm[i] -= h;
            const Eigen::Vector2d col = (f(dp) - f(dm)) / (2 * h);
            EXPECT_NEAR((col - a.W.col(i)).norm(), 0.0, 1e-6 * (1.0 + col.norm())) << i;
        }
        EXPECT_NEAR((f(qdd0) - (a.W * qdd0 + a.H)).norm(), 0.0, 1e-8 * (1.0 + f(qdd0).norm()));
        // At the ZMP the moment vanishes (eq. 6).
        const GroundWrench w = zm.wrench(stance, q, qd, qdd0, kGravity);
        if (w.force_n.z() > 1.0) {
            EXPECT_NEAR(zm.horizontalMoment(w, zm.zmp(w)).norm(), 0.0, 1e-9);
        }
    }
}

// Independent check of (F, M): F = Σ m_i (c̈_i − g), M_O = dL_O/dt − Σ c_i × m_i g, with the
// momentum from link Jacobians and its rate by central differences along q(t).
TEST(ZmpModel, GroundWrenchIsTheRateOfWholeBodyMomentum) {
    const auto& m = fixtureModel();
    const ZmpModel zm(m, test::kFixtureSoleHeight_m);
    const int stance = fixtureRoles().roles(stride::common::Side::kRight).stance_foot_link;
    std::mt19937 rng(11);
    const Eigen::VectorXd q0 = randomVector(rng, 14, 0.4);
    const Eigen::VectorXd qd0 = randomVector(rng, 14, 1.0);
    const Eigen::VectorXd qdd0 = randomVector(rng, 14, 3.0);
    auto momentum = [&](double t, Eigen::Vector3d& lin, Eigen::Vector3d& ang) {
        const Eigen::VectorXd q = q0 + qd0 * t + 0.5 * qdd0 * t * t;
        const Eigen::VectorXd qd = qd0 + qdd0 * t;
        const auto poses = m.forwardKinematics(q, stance);
        lin.setZero();
        ang.setZero();
        for (int l = 0; l < m.numLinks(); ++l) {
            const model::LinkInfo& li = m.link(l);
            const Eigen::Vector3d c = poses[static_cast<size_t>(l)] * li.com_m;
            const Eigen::Matrix<double, 6, Eigen::Dynamic> J =
                m.frameJacobian(q, l, stance, li.com_m);
            const Eigen::Vector3d v = J.topRows<3>() * qd, w = J.bottomRows<3>() * qd;
            const Eigen::Matrix3d R = poses[static_cast<size_t>(l)].linear();
            lin += li.mass_kg * v;
            ang += c.cross(li.mass_kg * v) + R * li.inertia_com_kgm2 * R.transpose() * w;
        }
    };
    const double h = 1e-5;
    Eigen::Vector3d lp, ap, lm, am;
    momentum(h, lp, ap);
    momentum(-h, lm, am);
    const Eigen::Vector3d com = m.centerOfMass(q0, stance);
    const Eigen::Vector3d f_ref = (lp - lm) / (2 * h) - m.totalMass() * kGravity;
    const Eigen::Vector3d m_ref = (ap - am) / (2 * h) - com.cross(m.totalMass() * kGravity);
    const GroundWrench w = zm.wrench(stance, q0, qd0, qdd0, kGravity);
    EXPECT_NEAR((w.force_n - f_ref).norm(), 0.0, 1e-4 * f_ref.norm());
    EXPECT_NEAR((w.moment_nm - m_ref).norm(), 0.0, 1e-4 * m_ref.norm());
}

TEST(ZmpModel, StaticZmpIsTheCentreOfMassProjection) {
    const auto& m = fixtureModel();
    const ZmpModel zm(m, test::kFixtureSoleHeight_m);
    const int stance = fixtureRoles().roles(stride::common::Side::kLeft).stance_foot_link;
    std::mt19937 rng(3);
    const Eigen::VectorXd q = randomVector(rng, 14, 0.3);
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(14);
    const GroundWrench w = zm.wrench(stance, q, z, z, kGravity);
    EXPECT_NEAR(w.force_n.z(), m.totalMass() * model::kStandardGravity_m_s2, 1e-9);
    EXPECT_NEAR((zm.zmp(w) - m.centerOfMass(q, stance).head<2>()).norm(), 0.0, 1e-10);
    // A foot not pressed on the ground has no ZMP.
    const GroundWrench none = zm.wrench(stance, q, z, z, Eigen::Vector3d::Zero());
    EXPECT_TRUE(std::isnan(zm.zmp(none).x()));
}

}  // namespace
}  // namespace stride::hzd
