// Impact model of eq. (7), steering paper: momentum conservation about the landing foot.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "stride/hzd/impact_map.hpp"
#include "test_helpers.hpp"

namespace stride::hzd {
namespace {

using test::fixtureModel;
using test::fixtureRoles;
using test::randomVector;

TEST(ImpactMap, KineticMatrixIsTheMassMatrix) {
    const auto& m = fixtureModel();
    const ImpactMap im(m);
    const int lf = m.linkIndex("left_foot"), rf = m.linkIndex("right_foot");
    std::mt19937 rng(8);
    const Eigen::VectorXd q = randomVector(rng, 14, 0.5);
    EXPECT_NEAR((im.kineticMatrix(q, rf, lf) - m.massMatrix(rf, q)).norm(), 0.0,
                1e-9 * m.massMatrix(rf, q).norm());
}

TEST(ImpactMap, InelasticAndTheImpulseIsTheMomentumJump) {
    const auto& m = fixtureModel();
    const ImpactMap im(m);
    const int lf = m.linkIndex("left_foot"), rf = m.linkIndex("right_foot");
    std::mt19937 rng(9);
    const Eigen::VectorXd q = randomVector(rng, 14, 0.4), qd = randomVector(rng, 14, 1.0);
    ImpactResult r;
    im.compute(q, qd, lf, rf, r);
    // A rigid inelastic impact loses kinetic energy (both energies in their own rooted model:
    // the same absolute motion of every link).
    const double t_minus = 0.5 * qd.dot(m.massMatrix(lf, q) * qd);
    const double t_plus = 0.5 * r.qd_plus.dot(m.massMatrix(rf, q) * r.qd_plus);
    EXPECT_LE(t_plus, t_minus + 1e-12);
    // The linear momentum jump equals the impulse; re-derive it from the CoM velocities.
    const Eigen::Matrix3d R_on = m.linkPose(q, rf, lf).linear();
    const Eigen::Vector3d v_minus = m.centerOfMassVelocity(q, qd, lf);
    const Eigen::Vector3d v_plus = R_on * m.centerOfMassVelocity(q, r.qd_plus, rf);
    EXPECT_NEAR((m.totalMass() * (v_plus - v_minus) - r.impulse_ns).norm(), 0.0, 1e-9);
}

// A motion in which the landing foot is already at rest (relative to the ground) is compatible
// with both contacts: nothing jumps and the ground gives no impulse.
TEST(ImpactMap, NoJumpWhenTheLandingFootIsAtRest) {
    const auto& m = fixtureModel();
    const ImpactMap im(m);
    const int lf = m.linkIndex("left_foot"), rf = m.linkIndex("right_foot");
    std::mt19937 rng(10);
    const Eigen::VectorXd q = randomVector(rng, 14, 0.4);
    const Eigen::MatrixXd J = m.frameJacobian(q, rf, lf);
    const Eigen::MatrixXd N = Eigen::FullPivLU<Eigen::MatrixXd>(J).kernel();
    ASSERT_EQ(N.cols(), 8);
    const Eigen::VectorXd qd = N * randomVector(rng, 8, 1.0);
    ImpactResult r;
    im.compute(q, qd, lf, rf, r);
    EXPECT_NEAR((r.qd_plus - qd).norm(), 0.0, 1e-9 * (1.0 + qd.norm()));
    EXPECT_NEAR(r.impulse_ns.norm(), 0.0, 1e-8);
}

}  // namespace
}  // namespace stride::hzd
