// Swing ankle rotation controller, eq. (12)–(17) and Appendix A–B, steering paper.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "stride/hzd/swing_ankle.hpp"
#include "test_helpers.hpp"

namespace stride::hzd {
namespace {

using test::fixtureModel;
using test::fixtureRoles;
using test::randomVector;

// ξ of eq. (13) against the rotation error R^d Rᵀ = Rot(k, φ): ξ = sin φ k (≈ φ k when small).
TEST(SwingAnkle, OrientationErrorIsTheRotationError) {
    std::mt19937 rng(1);
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Matrix3d R = Eigen::Quaterniond(Eigen::Vector4d(randomVector(rng, 4, 1.0)))
                                      .normalized()
                                      .toRotationMatrix();
        const Eigen::Vector3d axis = randomVector(rng, 3, 1.0).normalized();
        const double phi = 0.05 * (trial + 1);  // up to 1 rad
        const Eigen::Matrix3d Rd = Eigen::AngleAxisd(phi, axis).toRotationMatrix() * R;
        const Eigen::Vector3d xi = orientationError(R, Rd);
        EXPECT_NEAR((xi - std::sin(phi) * axis).norm(), 0.0, 1e-12);
        const Eigen::AngleAxisd err(Rd * R.transpose());
        EXPECT_NEAR((xi - err.angle() * err.axis()).norm(), 0.0, phi * phi * phi / 5.0);
    }
}

// Appendix A: ω and the q̈-free part of ω̇ of the swing foot against differences of the model.
TEST(SwingAnkle, AngularRatesMatchFiniteDifferences) {
    const auto& m = fixtureModel();
    const StanceRoles& r = fixtureRoles().roles(stride::common::Side::kLeft);
    std::mt19937 rng(2);
    const Eigen::VectorXd q = randomVector(rng, 14, 0.5), qd = randomVector(rng, 14, 2.0);
    auto rot = [&](double t) {
        return Eigen::Matrix3d(
            m.linkPose(q + qd * t, r.swing_foot_link, r.stance_foot_link).linear());
    };
    auto rates = [&](double t, Eigen::Vector3d& w, Eigen::Vector3d& b) {
        const Eigen::Matrix<double, 3, Eigen::Dynamic> Jw =
            m.frameJacobian(q + qd * t, r.swing_foot_link, r.stance_foot_link).bottomRows<3>();
        SwingAnkleController::angularRates(r, Jw, qd, w, b);
    };
    const double h = 1e-6;
    Eigen::Vector3d w, b, wp, bp, wm, bm;
    rates(0.0, w, b);
    rates(h, wp, bp);
    rates(-h, wm, bm);
    // ω: the skew part of Ṙ Rᵀ.
    const Eigen::Matrix3d W = (rot(h) - rot(-h)) / (2 * h) * rot(0).transpose();
    EXPECT_NEAR((w - Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0))).norm(), 0.0, 1e-7);
    // With q̈ = 0 along q + q̇ t, ω̇ is the bias alone.
    EXPECT_NEAR((b - (wp - wm) / (2 * h)).norm(), 0.0, 1e-6 * (1.0 + b.norm()));
}

// Eq. (17)/(B.5): W_s q̈ + H_s equals the left side of eq. (28), ξ̈ + K1/ε ξ̇ + K2/ε² ξ with the
// modification, ξ̈ = ω̇^d − ω̇ (eq. 14) evaluated by differences of ω and ω^d along a motion.
TEST(SwingAnkle, AccelerationConstraintIsEquation28) {
    const auto& m = fixtureModel();
    const StanceRoles& r = fixtureRoles().roles(stride::common::Side::kLeft);
    const ReferenceGait ref = test::syntheticReference();
    const Eigen::MatrixXd& E = fixtureRoles().legExchange();
    std::mt19937 rng(3);
    ReferenceSample s0;
    ref.atTheta(0.02, stride::common::Side::kLeft, E, s0);
    const Eigen::VectorXd q0 = s0.h + randomVector(rng, 14, 0.05);
    const Eigen::VectorXd qd0 = randomVector(rng, 14, 1.0);
    const Eigen::VectorXd qdd = randomVector(rng, 14, 4.0);
    StepStartPolynomial mod(2);
    mod.reset(Eigen::Vector2d(0.02, -0.01), Eigen::Vector2d(0.1, 0.2), -0.1, 0.7, 0.05);
    SwingAnkleGains gains;
    SwingAnkleController ctl(m, gains);

    auto state = [&](double t, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
        q = q0 + qd0 * t + 0.5 * qdd * t * t;
        qd = qd0 + qdd * t;
    };
    // ω − ω^d along the motion, with q^d = h(θ(t)).
    auto omegaError = [&](double t) {
        Eigen::VectorXd q, qd;
        state(t, q, qd);
        const double th = r.theta_coeff.dot(q), thd = r.theta_coeff.dot(qd);
        ReferenceSample s;
        ref.atTheta(th, stride::common::Side::kLeft, E, s);
        Eigen::Vector3d w, b, wd, bd;
        SwingAnkleController::angularRates(
            r, m.frameJacobian(q, r.swing_foot_link, r.stance_foot_link).bottomRows<3>(), qd, w, b);
        SwingAnkleController::angularRates(
            r, m.frameJacobian(s.h, r.swing_foot_link, r.stance_foot_link).bottomRows<3>(),
            Eigen::VectorXd(s.dh * thd), wd, bd);
        return Eigen::Vector3d(wd - w);
    };
    Eigen::VectorXd q, qd;
    state(0.0, q, qd);
    const double th = r.theta_coeff.dot(q), thd = r.theta_coeff.dot(qd);
    ReferenceSample s;
    ref.atTheta(th, stride::common::Side::kLeft, E, s);
    SwingAnkleController::Input in;
    in.q = &q;
    in.qd = &qd;
    in.h = &s.h;
    in.dh = &s.dh;
    in.ddh = &s.ddh;
    in.theta = th;
    in.theta_rate = thd;
    in.roles = &r;
    in.modification = &mod;
    SwingAnkleController::Output out;
    ctl.step(in, out);
    EXPECT_NEAR((out.xi_rate - omegaError(0.0)).norm(), 0.0, 1e-12);

    const double h = 1e-5;
    const Eigen::Vector3d xidd = (omegaError(h) - omegaError(-h)) / (2 * h);
    // Modification along the same motion: ξ_c(θ(t)) and its time derivatives.
    auto xc = [&](double t) {
        Eigen::VectorXd qq, qqd, v, d1, d2;
        state(t, qq, qqd);
        mod.evaluate(r.theta_coeff.dot(qq), v, d1, d2);
        return Eigen::Vector2d(v);
    };
    const Eigen::Vector2d c0 = xc(0.0);
    const Eigen::Vector2d cd = (xc(h) - xc(-h)) / (2 * h);
    const Eigen::Vector2d cdd = (xc(h) - 2 * c0 + xc(-h)) / (h * h);
    const double k1 = gains.k1 / gains.epsilon_s,
                 k2 = gains.k2 / (gains.epsilon_s * gains.epsilon_s);
    const Eigen::Vector2d lhs = xidd.head<2>() - cdd + k1 * (out.xi_rate.head<2>() - cd) +
                                k2 * (out.xi.head<2>() - c0);  // eq. (28)
    EXPECT_NEAR((out.Ws * qdd + out.Hs - lhs).norm(), 0.0, 1e-3 * (1.0 + lhs.norm()));
}

}  // namespace
}  // namespace stride::hzd
